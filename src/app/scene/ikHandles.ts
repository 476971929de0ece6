/**
 * The IK handles drawn over the figure, per arm: the target (green when reached, red when not),
 * the articulator marker and the elbow handle that swings the elbow about the shoulder–target
 * axis (with that axis drawn as a thin line). Drawn on top of the body so they are never hidden.
 * The target and the articulator are drawn as rings facing the camera, so the contact point stays
 * visible in their middle; the target ring fades while the articulator is on it.
 */
import * as THREE from "three";
import type { Side } from "../../core/boneNames.ts";
import type { Rig } from "../state/rig.ts";

export type HandleKind = "target" | "elbow";

export interface HandleTag {
  readonly handle: HandleKind;
  readonly side: Side;
}

const RING_NORMAL = new THREE.Vector3(0, 0, 1);
const _axis = new THREE.Vector3();
const REACHED = 0x3ddc84;
const UNREACHED = 0xff4d4d;

/** Within this distance (m) the articulator is on the target: the ring fades. */
export const ON_TARGET = 0.003;
const RING_OPACITY = 0.95;
const RING_FADED = 0.3;

let ringTexture: THREE.DataTexture | null = null;
/** A white ring with a dark rim on a transparent square (built by code, no DOM needed). */
function ring(): THREE.DataTexture {
  if (ringTexture) return ringTexture;
  const n = 64, data = new Uint8Array(n * n * 4);
  for (let y = 0; y < n; y++) {
    for (let x = 0; x < n; x++) {
      const r = Math.hypot(x + 0.5 - n / 2, y + 0.5 - n / 2) / (n / 2);
      const band = r > 0.62 && r < 0.96;
      const rim = band && (r < 0.7 || r > 0.88);
      const i = 4 * (y * n + x);
      const v = rim ? 40 : 255;
      data[i] = data[i + 1] = data[i + 2] = v;
      data[i + 3] = band ? 255 : 0;
    }
  }
  ringTexture = new THREE.DataTexture(data, n, n);
  ringTexture.needsUpdate = true;
  return ringTexture;
}

function ringSprite(color: number, size: number): THREE.Sprite {
  const s = new THREE.Sprite(new THREE.SpriteMaterial({ map: ring(), color, depthTest: false, transparent: true, opacity: RING_OPACITY }));
  s.scale.set(size, size, 1);
  s.renderOrder = 12;
  s.raycast = () => {}; // the target's invisible sphere takes the presses
  return s;
}

function onTop(material: THREE.Material): THREE.Material {
  material.depthTest = false;
  material.transparent = true;
  return material;
}

class ArmHandles {
  readonly target: THREE.Mesh;
  readonly elbow: THREE.Mesh;
  /** The ring's press area: an invisible disc filling it, so a press in its middle grabs it. */
  readonly elbowGrip: THREE.Mesh;
  readonly articulator: THREE.Mesh;
  readonly axis: THREE.Line;
  /** Invisible: the press area of the target; `targetRing` is what is drawn. */
  private readonly targetMaterial = new THREE.MeshBasicMaterial({ color: REACHED, visible: false });
  readonly targetRing = ringSprite(REACHED, 0.036);
  readonly articulatorRing = ringSprite(0xffd33d, 0.014);
  private readonly axisPositions: THREE.BufferAttribute;
  private reached = true;

  constructor(
    group: THREE.Group,
    readonly side: Side,
  ) {
    this.target = new THREE.Mesh(new THREE.SphereGeometry(0.015, 20, 14), onTop(this.targetMaterial));
    this.target.userData = { handle: "target", side } satisfies HandleTag;
    this.target.renderOrder = 10;
    this.elbow = new THREE.Mesh(new THREE.TorusGeometry(0.045, 0.008, 8, 28), onTop(new THREE.MeshBasicMaterial({ color: 0x58a6ff, opacity: 0.9 })));
    this.elbow.userData = { handle: "elbow", side } satisfies HandleTag;
    this.elbow.renderOrder = 10;
    this.elbowGrip = new THREE.Mesh(new THREE.SphereGeometry(0.05, 12, 8), new THREE.MeshBasicMaterial({ visible: false }));
    this.elbowGrip.userData = this.elbow.userData;
    this.elbow.add(this.elbowGrip);
    this.target.add(this.targetRing);
    this.articulator = new THREE.Mesh(new THREE.SphereGeometry(0.0015, 8, 6), onTop(new THREE.MeshBasicMaterial({ color: 0xffd33d })));
    this.articulator.renderOrder = 11;
    this.articulator.add(this.articulatorRing);
    const geom = new THREE.BufferGeometry();
    this.axisPositions = new THREE.BufferAttribute(new Float32Array(6), 3);
    geom.setAttribute("position", this.axisPositions);
    this.axis = new THREE.Line(geom, onTop(new THREE.LineBasicMaterial({ color: 0x58a6ff, opacity: 0.5 })));
    this.axis.frustumCulled = false;
    group.add(this.target, this.elbow, this.articulator, this.axis);
  }

  update(rig: Rig): void {
    const t = rig.shownTarget[this.side];
    this.target.position.set(t[0], t[1], t[2]);
    const reached = rig.reach[this.side].status === "ok";
    if (reached !== this.reached) {
      this.reached = reached;
      this.targetMaterial.color.setHex(reached ? REACHED : UNREACHED);
      this.targetRing.material.color.setHex(reached ? REACHED : UNREACHED);
    }
    const a = rig.articulatorPosition[this.side];
    this.articulator.position.set(a[0], a[1], a[2]);
    // Not Math.hypot: its arguments cross into the builtin boxed (heap numbers on every move of a drag).
    const dx = a[0] - t[0], dy = a[1] - t[1], dz = a[2] - t[2];
    const on = dx * dx + dy * dy + dz * dz <= ON_TARGET * ON_TARGET;
    this.targetRing.material.opacity = on ? RING_FADED : RING_OPACITY;
    const chain = rig.chains[this.side];
    const e = rig.fk.worldPosition[chain.elbow];
    const s = rig.fk.worldPosition[chain.shoulder];
    this.elbow.position.set(e[0], e[1], e[2]);
    // The ring lies in the plane of the elbow's circle: its normal is the shoulder–target axis.
    _axis.set(t[0] - s[0], t[1] - s[1], t[2] - s[2]);
    if (_axis.lengthSq() > 1e-12) this.elbow.quaternion.setFromUnitVectors(RING_NORMAL, _axis.normalize());
    const p = this.axisPositions.array as Float32Array;
    p[0] = s[0];
    p[1] = s[1];
    p[2] = s[2];
    p[3] = t[0];
    p[4] = t[1];
    p[5] = t[2];
    this.axisPositions.needsUpdate = true;
  }
}

export class IkHandles {
  readonly group = new THREE.Group();
  readonly arms: Readonly<Record<Side, ArmHandles>>;

  constructor() {
    this.group.name = "ik-handles";
    this.arms = { left: new ArmHandles(this.group, "left"), right: new ArmHandles(this.group, "right") };
  }

  /** Meshes that pointer picking tests first. */
  get pickables(): THREE.Object3D[] {
    return [this.arms.left.target, this.arms.right.target, this.arms.left.elbowGrip, this.arms.right.elbowGrip];
  }

  update(rig: Rig): void {
    this.arms.left.update(rig);
    this.arms.right.update(rig);
  }
}
