/**
 * The collision model drawn on request: every capsule of the core's collision model of the body
 * shown (`collisionModelOf(store.model)`), as a translucent mesh with a wireframe over it, placed
 * from the rig's FK at each scene sync. Meshes and geometries are built once per body model (again
 * when an avatar changes `store.model`); following the pose allocates nothing.
 */
import * as THREE from "three";
import type { BodyModel } from "../../core/bodyModel.ts";
import { type CapsulePlacement, type CollisionModel, collisionModelOf, createCapsulePlacement, placeCapsules } from "../../core/collision/index.ts";
import type { DocumentStore } from "../state/documentStore.ts";
import { button, setAttr } from "../ui/dom.ts";

const COLORS: Record<string, number> = { torso: 0x3a8ee6, neck: 0x3a8ee6, head: 0x3a8ee6, upperArm: 0x2fbf71, forearm: 0x2fbf71, hand: 0xe6a23a, finger: 0xe6a23a };

export class CollisionView {
  readonly group = new THREE.Group();
  /** The toolbar toggle. */
  readonly button: HTMLButtonElement;
  private model: BodyModel | null = null;
  private collision: CollisionModel | null = null;
  private placement: CapsulePlacement | null = null;
  private meshes: THREE.Mesh[] = [];
  private readonly fill = new Map<number, THREE.MeshBasicMaterial>();
  private readonly wire = new Map<number, THREE.MeshBasicMaterial>();
  private readonly a = new THREE.Vector3();
  private readonly b = new THREE.Vector3();
  private readonly axis = new THREE.Vector3();
  private readonly up = new THREE.Vector3(0, 1, 0);

  constructor(
    private readonly store: DocumentStore,
    private readonly requestRender: () => void,
  ) {
    this.group.name = "collision-body";
    this.group.visible = false;
    this.group.renderOrder = 10;
    this.button = button("Capsules", () => this.setShown(!this.shown), {
      "aria-label": "Collision body", // the toolbar shows the short label (toolbar.ts)
      "aria-pressed": "false",
      title: "Show the collision body: the capsules the penetration report and body avoidance test (torso, neck, head, arms, hands)",
    });
  }

  get shown(): boolean {
    return this.group.visible;
  }

  /** The capsules drawn (names), for tests and the page. */
  get capsuleNames(): string[] {
    return this.meshes.map((m) => m.name);
  }

  setShown(on: boolean): void {
    this.group.visible = on;
    setAttr(this.button, "aria-pressed", String(on));
    this.update();
    this.requestRender();
  }

  /** Follows the pose in the rig's FK (call after each scene sync); rebuilds when the body model changed. */
  update(): void {
    if (!this.group.visible) return;
    if (this.model !== this.store.model) this.build(this.store.model);
    const collision = this.collision!, placement = this.placement!;
    placeCapsules(collision, this.store.rig.fk, placement);
    const e = placement.ends;
    for (let i = 0; i < this.meshes.length; i++) {
      const m = this.meshes[i];
      this.a.set(e[6 * i], e[6 * i + 1], e[6 * i + 2]);
      this.b.set(e[6 * i + 3], e[6 * i + 4], e[6 * i + 5]);
      m.position.addVectors(this.a, this.b).multiplyScalar(0.5);
      this.axis.subVectors(this.b, this.a);
      const length = this.axis.length();
      if (length > 1e-9) m.quaternion.setFromUnitVectors(this.up, this.axis.multiplyScalar(1 / length));
      else m.quaternion.identity();
      m.updateMatrix();
    }
  }

  private material(map: Map<number, THREE.MeshBasicMaterial>, color: number, wireframe: boolean): THREE.MeshBasicMaterial {
    let m = map.get(color);
    if (!m) {
      m = new THREE.MeshBasicMaterial({ color, transparent: true, opacity: wireframe ? 0.55 : 0.22, wireframe, depthWrite: false, depthTest: !wireframe });
      map.set(color, m);
    }
    return m;
  }

  private build(model: BodyModel): void {
    for (const m of this.meshes) {
      m.geometry.dispose();
      this.group.remove(m);
    }
    this.model = model;
    this.collision = collisionModelOf(model);
    this.placement = createCapsulePlacement(this.collision);
    this.meshes = this.collision.capsules.map((c) => {
      const length = Math.hypot(c.b[0] - c.a[0], c.b[1] - c.a[1], c.b[2] - c.a[2]);
      const big = c.part === "torso" || c.part === "head" || c.part === "neck";
      const geometry = new THREE.CapsuleGeometry(c.radius, length, big ? 6 : 3, big ? 16 : 8);
      const color = COLORS[c.part];
      const mesh = new THREE.Mesh(geometry, this.material(this.fill, color, false));
      mesh.add(new THREE.Mesh(geometry, this.material(this.wire, color, true)));
      mesh.name = c.name;
      mesh.matrixAutoUpdate = false;
      mesh.renderOrder = 10;
      this.group.add(mesh);
      return mesh;
    });
  }
}
