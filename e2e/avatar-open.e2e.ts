// The user's avatar in Chromium: File → Open avatar… and drop, for VRM 1.0, VRM 0.x and a
// Mixamo glb made by code in this process (test/fixtures/avatars.ts); every tool on its model —
// a target drag, picking the articulator on its skinned mesh, FK, key, play, undo — and the bad
// files (corrupt, not a humanoid, too large) with the work untouched.
import { describe, expect, it } from "vitest";
import { AVATAR_FIXTURES, type AvatarFixtureKey, writeAvatarFile } from "../test/fixtures/avatars.ts";
import { installFileReaderShim } from "../src/formats/gltf/nodeShims.ts";
import { readAvatar } from "../src/formats/avatar/avatarFile.ts";
import { avatarRecord } from "../src/formats/avatarRecord.ts";
import { createProject, projectToJson } from "../src/formats/projectDocument.ts";
import { createPose } from "../src/core/pose.ts";
import { createFkData, forwardKinematics } from "../src/core/forwardKinematics.ts";
import { collisionModelOf } from "../src/core/collision/index.ts";
import { settled, useApp } from "./support/app.ts";
import { type V3, dist, rayPlane } from "./support/geometry.ts";
import { scrubTo } from "./support/timeline.ts";

const files = new Map<AvatarFixtureKey, Buffer>();

const hook = <T>(fn: (h: NonNullable<Window["__elbowroom"]>) => T): Promise<T> => page.evaluate(`(${fn.toString()})(window.__elbowroom)`) as Promise<T>;

async function avatarBytes(key: AvatarFixtureKey): Promise<Buffer> {
  let b = files.get(key);
  if (!b) {
    b = Buffer.from(await writeAvatarFile(AVATAR_FIXTURES[key]));
    files.set(key, b);
  }
  return b;
}

const fileName = (key: AvatarFixtureKey) => `${AVATAR_FIXTURES[key].name}.${AVATAR_FIXTURES[key].format === "glb" ? "glb" : "vrm"}`;

/** Opens through the File menu's hidden input (what File → Open avatar… clicks). */
async function openAvatar(key: AvatarFixtureKey): Promise<void> {
  await page.setInputFiles('input[aria-label="open avatar file"]', { name: fileName(key), mimeType: "application/octet-stream", buffer: await avatarBytes(key) });
  await page.locator(".avatar-status").waitFor({ state: "visible" });
  await settled(page);
}

/** Drops bytes on the viewport as a file, through a DataTransfer. */
async function drop(name: string, bytes: Buffer): Promise<void> {
  await page.evaluate(
    ({ name, data }) => {
      const dt = new DataTransfer();
      dt.items.add(new File([Uint8Array.from(atob(data), (c) => c.charCodeAt(0))], name));
      const target = document.querySelector("canvas")!;
      target.dispatchEvent(new DragEvent("dragover", { dataTransfer: dt, bubbles: true, cancelable: true }));
      target.dispatchEvent(new DragEvent("drop", { dataTransfer: dt, bubbles: true, cancelable: true }));
    },
    { name, data: bytes.toString("base64") },
  );
}

/** Largest distance between the avatar file's own bones and the model's FK joints, metres. */
async function bonesOffFk(): Promise<number> {
  const [bones, joints] = await Promise.all([hook((h) => h.avatar.bones()), hook((h) => h.joints())]);
  const names = Object.keys(bones);
  expect(names.length).toBeGreaterThan(20);
  return Math.max(...names.map((n) => dist(bones[n], joints[n])));
}

async function dragRightTarget(dx: number, dy: number): Promise<V3> {
  const t = (await hook((h) => h.ik())).right.shownTarget;
  const p0 = await page.evaluate((t) => window.__elbowroom!.project(t), t);
  expect((await page.evaluate(({ x, y }) => window.__elbowroom!.hitAt(x, y), p0)).handle).toBe("right target");
  await page.mouse.move(p0.x, p0.y);
  await page.mouse.down();
  const end = { x: p0.x + dx, y: p0.y + dy };
  await page.mouse.move(end.x, end.y, { steps: 6 });
  await page.mouse.up();
  await settled(page);
  const drag = await hook((h) => h.lastDrag());
  const ray = await page.evaluate(({ x, y }) => window.__elbowroom!.ray(x, y), end);
  const onPlane = rayPlane(ray.origin, ray.direction, drag.planePoint, drag.planeNormal);
  return [onPlane[0] + drag.grabOffset[0], onPlane[1] + drag.grabOffset[1], onPlane[2] + drag.grabOffset[2]];
}

const { app, page } = useApp({ view: "Front" });

describe("opening an avatar", () => {
  it("VRM 1.0: the avatar's skinned mesh replaces the figure, its bones sit on the model's FK (1e-5 m), a target drag puts the articulator on the dropped point (1 mm) on the avatar's model, and the skin follows", async () => {
    const before = await hook((h) => h.angles());
    await openAvatar("vrm1");
    const shown = await hook((h) => h.avatar.shown());
    expect(shown?.name).toBe("vrm1-tpose.vrm");
    expect(shown?.format).toBe("vrm1");
    expect(await hook((h) => h.avatar.record()?.file)).toBe("vrm1-tpose.vrm");
    // The pose's angles are kept: they mean the same on every body.
    expect(await hook((h) => h.angles())).toEqual(before);
    expect(await bonesOffFk()).toBeLessThan(1e-5);
    expect(await page.locator(".avatar-status").textContent()).toMatch(/Avatar vrm1-tpose\.vrm \(VRM 1\.0, 1\.\d\d m/);
    await app.screenshot("avatar-vrm1-open");

    const expected = await dragRightTarget(-30, -40);
    expect((await hook((h) => h.ik())).right.status).toBe("ok");
    expect(dist(await hook((h) => h.articulators().right), expected)).toBeLessThan(1e-3);
    // The articulator is the avatar model's index tip, and the skinned avatar's bones follow the solve.
    const lm = await hook((h) => h.landmarks());
    expect(dist(lm.rightIndexTip, expected)).toBeLessThan(1e-3);
    expect(await bonesOffFk()).toBeLessThan(1e-5);
    expect((await hook((h) => h.history())).undoLabel).toBe("Move IK target");
    // Undo the drag, then undo the open: the default figure comes back with the pose from before.
    await page.keyboard.press("Control+z");
    await page.keyboard.press("Control+z");
    await settled(page);
    expect(await hook((h) => h.avatar.shown())).toBeNull();
    expect(await hook((h) => h.angles())).toEqual(before);
    await page.keyboard.press("Control+Shift+z");
    await settled(page);
    expect((await hook((h) => h.avatar.shown()))?.name).toBe("vrm1-tpose.vrm");
  });

  it("VRM 0.x (facing −Z in its file) dropped on the page: shown facing +Z, bones on FK, the articulator picked on its hand's skinned mesh, the target snapped onto its chin's skin and following it", async () => {
    await drop(fileName("vrm0"), await avatarBytes("vrm0"));
    await page.locator(".avatar-status").waitFor({ state: "visible" });
    await settled(page);
    expect((await hook((h) => h.avatar.shown()))?.format).toBe("vrm0");
    expect(await bonesOffFk()).toBeLessThan(1e-5);
    // The nose is in front of the head (+Z): the avatar faces the Front camera.
    const lm = await hook((h) => h.landmarks());
    const joints = await hook((h) => h.joints());
    expect(lm.nose[2] - joints.head[2]).toBeGreaterThan(0.03);
    // Pick the articulator on the right hand's skinned mesh: the middle of the palm, as the Front camera sees it.
    const hand = joints.rightHand, knuckle = joints.rightMiddleProximal;
    const p = await page.evaluate((w) => window.__elbowroom!.project(w), [(hand[0] + knuckle[0]) / 2, (hand[1] + knuckle[1]) / 2, (hand[2] + knuckle[2]) / 2] as V3);
    const hit = await page.evaluate(({ x, y }) => window.__elbowroom!.hitAt(x, y), p);
    expect(hit.handle).toBeNull();
    expect(hit.joint).toMatch(/^right(Hand|Thumb|Index|Middle|Ring|Little)/);
    // What is hit is one of the avatar's pick meshes (its own skin, split by joint), not the default figure.
    expect(await page.evaluate(({ x, y }) => window.__elbowroom!.avatar.hitMesh(x, y), p)).toMatch(/-pick-\d+$/);
    await page.keyboard.press("a");
    await page.mouse.click(p.x, p.y);
    await settled(page);
    const ref = (await hook((h) => h.articulatorRefs())).right;
    expect(ref.joint).toBe(hit.joint);
    expect(ref.landmark).toBeNull();
    // The new articulator is the clicked point on the avatar's skin (hit point), within 0.1 mm.
    expect(dist(await hook((h) => h.articulators().right), hit.point!)).toBeLessThan(1e-4);
    expect((await hook((h) => h.history())).undoLabel).toBe("Set articulator");
    // Snap the target to the avatar's chin landmark: the picked point goes onto it, and follows when the neck bends.
    await page.getByRole("combobox", { name: "right snap target" }).selectOption("chin");
    await settled(page);
    expect((await hook((h) => h.ik())).right.status).toBe("ok");
    // On the skin: the picked point goes onto its skin target on the chin (the IK target, 1e-6 m) —
    // the chin moved out along the head capsule's normal by the point's offset in the hand capsule
    // that carries it (here the round palm capsule, measured 27.7 mm; the chin landmark itself may
    // lie inside the fitted head capsule) — and keeps the same place relative to the chin as the neck bends.
    const snapped = await hook((h) => ({ a: h.articulators().right, t: h.ik().right.target, chin: h.landmarks().chin }));
    expect(dist(snapped.a, snapped.t)).toBeLessThan(1e-6);
    expect(dist(snapped.a, snapped.chin)).toBeGreaterThan(0.001);
    expect(dist(snapped.a, snapped.chin)).toBeLessThan(0.03);
    await page.getByRole("slider", { name: "neck flexion", exact: true }).fill("15");
    await settled(page);
    const after = await hook((h) => h.landmarks());
    expect(dist(after.chin, lm.chin)).toBeGreaterThan(0.005);
    const bent = await hook((h) => ({ a: h.articulators().right, t: h.ik().right.target }));
    expect(dist(bent.a, bent.t)).toBeLessThan(1e-6);
    // Within 1.1 mm (measured 1.03 mm on the fitted VRM 0.x: the stand-off follows the head
    // capsule's normal and the hand's turn, both of which change as the neck bends).
    expect(Math.abs(dist(bent.a, after.chin) - dist(snapped.a, snapped.chin))).toBeLessThan(1.1e-3);
    expect(await bonesOffFk()).toBeLessThan(1e-5);
  });

  it("Mixamo glb: key a pose, change it, play: the avatar plays the keyed angles and its bones follow", async () => {
    await openAvatar("mixamo");
    expect((await hook((h) => h.avatar.shown()))?.format).toBe("gltf");
    expect(await bonesOffFk()).toBeLessThan(1e-5);
    const elbow = async () => (await hook((h) => h.pose())).joints.rightLowerArm.flexion;
    const keyed = await elbow();
    expect(keyed).toBeCloseTo(88, 9);
    await page.keyboard.press("k");
    await settled(page);
    expect(await page.locator(".key-marker").count()).toBeGreaterThan(0);
    await page.getByRole("slider", { name: "rightLowerArm flexion", exact: true }).fill("20");
    await settled(page);
    expect(await elbow()).toBeCloseTo(20, 9);
    // (A focused slider keeps Home for itself.)
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await page.keyboard.press("Home");
    await settled(page);
    expect(await elbow()).toBeCloseTo(keyed, 9);
    await page.keyboard.press(" ");
    await page.waitForTimeout(300);
    await page.keyboard.press(" ");
    await settled(page);
    expect(await bonesOffFk()).toBeLessThan(1e-5);
    expect(await hook((h) => h.avatar.record()?.file)).toBe("mixamo.glb");
  });
});

describe("projects and the avatar", () => {
  it("FOOD opened on the tall glb avatar is retargeted: the report panel lists its keys and contacts before/after (mm), and at the tap the fingertip's skin is on this avatar's mouth", async () => {
    await openAvatar("tall");
    await page.getByText("Examples", { exact: true }).click();
    await page.getByRole("menuitem", { name: "FOOD", exact: true }).click();
    // Opening the avatar changed the project (it records the avatar): the app asks first.
    await page.getByRole("button", { name: "Open", exact: true }).click();
    const panel = page.getByRole("region", { name: "Retarget report" });
    await panel.waitFor({ state: "visible" });
    await settled(page);
    expect(await hook((h) => h.avatar.record()?.file)).toBe("tall-1.95m-long-arms.glb");
    const contacts = panel.getByRole("table", { name: "retargeted contacts" }).locator("tbody tr");
    expect(await contacts.count()).toBe(2);
    for (let i = 0; i < 2; i++) {
      const cells = await contacts.nth(i).locator("td").allTextContents();
      expect(cells[3]).toBe("mouth");
      expect(Number(cells[4])).toBeGreaterThan(1); // the angles alone miss the mouth on a 1.95 m body
      expect(Number(cells[5])).toBeLessThan(1);
    }
    // Every arm key of FOOD (its 10 of 25 keys; the others are torso and hand keys, copied as they are).
    expect(await panel.getByRole("table", { name: "retargeted keys" }).locator("tbody tr").count()).toBe(10);
    expect(await panel.locator(".retarget-counts").textContent()).toMatch(/^10 keys, 2 contacts; worst after the new solve \d+\.\d+ mm; \d+ infeasible; \d+ needing a look\.$/);
    await app.screenshot("avatar-retarget-report");
    const box = (await page.locator(".timeline-ruler").boundingBox())!;
    await page.mouse.click(box.x + (box.width * 0.2) / 2, box.y + box.height / 2);
    await settled(page);
    const lm = await hook((h) => h.landmarks());
    // The fingertip's skin on this avatar's mouth: the finger's side on the lips (as on the default
    // figure), so its apex one radius of this avatar's fitted distal capsule off the mouth — played
    // with the capsules the project's avatar record carries (12.61 mm; the landmark-built 9.5 mm
    // before the record carried them). Measured |distance − radius| 3e-17 m.
    const file = await readAvatar(new Uint8Array(await avatarBytes("tall")), fileName("tall"));
    const radius = collisionModelOf(file.avatar.model).capsules.find((c) => c.name === "rightMiddleDistal")!.radius;
    expect(Math.abs(dist(lm.rightMiddleTip, lm.mouth) - radius)).toBeLessThan(1e-9);
    expect(await bonesOffFk()).toBeLessThan(1e-5);
  });

  it("a project recording an avatar whose file is not open shows the recorded proportions on the default figure and says so; opening the file then shows the avatar", async () => {
    const bytes = await avatarBytes("child");
    const file = await readAvatar(new Uint8Array(bytes), fileName("child"));
    const project = { ...projectToJson(createProject(1.2)), avatar: avatarRecord(file.name, file.sha256, file.avatar.model, file.avatar.missing) };
    await page.setInputFiles('input[aria-label="open project file"]', { name: "child-project.json", mimeType: "application/json", buffer: Buffer.from(JSON.stringify(project)) });
    const status = page.locator(".avatar-status");
    await status.waitFor({ state: "visible" });
    await settled(page);
    expect(await status.textContent()).toContain("Avatar child-1.2m.vrm is not loaded: showing its recorded proportions (1.20 m) on the default figure; open the file to see the avatar.");
    expect(await hook((h) => h.avatar.shown())).toBeNull();
    expect(await hook((h) => h.avatar.stature())).toBeCloseTo(file.avatar.model.stature, 12);
    // The default figure is drawn on the recorded model: FK of the pose on screen on the child's model.
    const pose = createPose(file.avatar.model);
    pose.angles.set(await hook((h) => h.angles()));
    const fk = createFkData(file.avatar.model);
    forwardKinematics(file.avatar.model, pose, fk);
    const joints = await hook((h) => h.joints());
    for (const j of file.avatar.model.joints) expect(dist(joints[j.name], Array.from(fk.worldPosition[j.index]))).toBeLessThan(1e-9);
    // The figure drawn is a new default figure of the recorded proportions: its head mesh is at the child's head.
    expect(joints.head[1]).toBeLessThan(1.2);
    await app.screenshot("avatar-recorded-proportions");
    await openAvatar("child");
    expect((await hook((h) => h.avatar.shown()))?.name).toBe("child-1.2m.vrm");
    expect(await bonesOffFk()).toBeLessThan(1e-5);
  });
});

describe("face keys on a VRM avatar (three-vrm expressions and look-at)", () => {
  const RAD = 180 / Math.PI;
  const faceData = async () => ({
    weights: JSON.parse((await page.locator(".face-timeline").getAttribute("data-weights")) ?? "{}") as Record<string, number>,
    gaze: JSON.parse((await page.locator(".face-timeline").getAttribute("data-gaze")) ?? "{}") as { active: boolean; left: [number, number]; right: [number, number] },
  });
  async function keyExpression(name: string, weight: number): Promise<void> {
    await page.getByRole("combobox", { name: "expression", exact: true }).fill(name);
    await page.getByRole("slider", { name: "expression weight" }).fill(String(weight));
    await page.getByRole("button", { name: "Key expression" }).click();
    await settled(page);
  }

  it("expression keys set three-vrm's expression weights as the timeline evaluates them; a gaze key sets its look-at (yaw, pitch negated) and its lookLeft/Right weights; an expression it lacks is named", async () => {
    await page.setInputFiles('input[aria-label="open avatar file"]', { name: "faces.vrm", mimeType: "application/octet-stream", buffer: withVrmFace(await avatarBytes("vrm1")) });
    await page.locator(".avatar-status").waitFor({ state: "visible" });
    await settled(page);
    expect(Object.keys((await hook((h) => h.avatar.vrmFace()))!.weights).sort()).toEqual(["aa", "happy", "lookDown", "lookLeft", "lookRight", "lookUp"]);
    await scrubTo(page, 0);
    await keyExpression("happy", 0);
    await keyExpression("aa", 1);
    await scrubTo(page, 0.5);
    await keyExpression("happy", 1);
    await scrubTo(page, 0.25);
    const { weights } = await faceData();
    expect(weights.happy).toBeGreaterThan(0.05);
    expect(weights.happy).toBeLessThan(0.95);
    const vrm = (await hook((h) => h.avatar.vrmFace()))!;
    expect(vrm.weights.happy).toBeCloseTo(weights.happy, 6); // three-vrm stores float weights
    expect(vrm.weights.aa).toBe(1);
    expect(await page.locator(".face-notice").textContent()).toBe("");

    // Gaze at the right hand: three-vrm's look-at gets the eyes' mean yaw and pitch (degrees; its pitch is down-positive).
    await page.getByRole("combobox", { name: "gaze target" }).selectOption("right hand");
    await page.getByRole("button", { name: "Key gaze" }).click();
    await settled(page);
    const { gaze } = await faceData();
    expect(gaze.active).toBe(true);
    const yaw = ((gaze.left[0] + gaze.right[0]) / 2) * RAD, pitch = ((gaze.left[1] + gaze.right[1]) / 2) * RAD;
    expect(Math.abs(yaw)).toBeGreaterThan(1);
    const face = (await hook((h) => h.avatar.vrmFace()))!;
    expect(face.lookAt!.yaw).toBeCloseTo(yaw, 9);
    expect(face.lookAt!.pitch).toBeCloseTo(-pitch, 9);
    // The hand is to the avatar's right: an expression-type look-at turns that into lookRight.
    expect(face.weights.lookRight + face.weights.lookLeft).toBeGreaterThan(0.01);

    await keyExpression("browRaise", 1);
    expect(await page.locator(".face-notice").textContent()).toMatch(/The avatar has no expression "browRaise"/);
  });
});

describe("bad avatar files", () => {
  async function workState() {
    return { angles: await hook((h) => h.angles()), history: await hook((h) => h.history()), keys: await page.locator(".key-marker").count(), stature: await hook((h) => h.avatar.stature()) };
  }

  async function makeWork(): Promise<void> {
    await page.getByRole("slider", { name: "rightLowerArm flexion", exact: true }).fill("45");
    await settled(page);
    await page.keyboard.press("k");
    await settled(page);
  }

  it("a corrupt file (a truncated VRM) shows a message naming the file and the problem; pose, keys and undo are untouched", async () => {
    await makeWork();
    const before = await workState();
    const bytes = (await avatarBytes("vrm1")).subarray(0, 4000);
    await page.setInputFiles('input[aria-label="open avatar file"]', { name: "broken.vrm", mimeType: "application/octet-stream", buffer: Buffer.from(bytes) });
    const message = page.locator(".avatar-message");
    await message.waitFor({ state: "visible" });
    expect(await message.textContent()).toMatch(/^Could not open avatar broken\.vrm: corrupt: .+ Your work is unchanged\./);
    expect(await workState()).toEqual(before);
    expect(await hook((h) => h.avatar.shown())).toBeNull();
  });

  it("a glb that is not a humanoid (a cube) names the bones it lacks; dropped, not taken for a project file; the work is untouched", async () => {
    await makeWork();
    const before = await workState();
    const cube = await cubeGlb();
    await drop("cube.glb", cube);
    const message = page.locator(".avatar-message");
    await message.waitFor({ state: "visible" });
    expect(await message.textContent()).toMatch(/^Could not open avatar cube\.glb: not a humanoid: missing hips, spine, head, .*leftUpperArm.* \(0 bones recognised by VRM, Mixamo, Unreal or VRoid names\)\. Your work is unchanged\./);
    expect(await page.locator(".file-message").isHidden()).toBe(true);
    expect(await workState()).toEqual(before);
  });

  it("a file over 100 MiB is refused by its size before it is read; the work is untouched", async () => {
    await makeWork();
    const before = await workState();
    // A File whose size is over the limit: a sparse Blob of 101 MiB made in the page.
    await page.evaluate(() => {
      const input = document.querySelector<HTMLInputElement>('input[aria-label="open avatar file"]')!;
      const dt = new DataTransfer();
      dt.items.add(new File([new Blob([new ArrayBuffer(101 * 1024 * 1024)])], "huge.vrm"));
      input.files = dt.files;
      input.dispatchEvent(new Event("change"));
    });
    const message = page.locator(".avatar-message");
    await message.waitFor({ state: "visible" });
    expect(await message.textContent()).toMatch(/^Could not open avatar huge\.vrm: too large: 101\.0 MiB, the limit is 100 MiB \(refused before reading it\)\. Your work is unchanged\./);
    expect(await workState()).toEqual(before);
  });
});

/** The VRM 1.0 file with expressions happy, aa and the look-at ones (no binds) and an expression-type look-at. */
function withVrmFace(glb: Buffer): Buffer {
  const jsonLength = glb.readUInt32LE(12);
  const json = JSON.parse(glb.subarray(20, 20 + jsonLength).toString("utf8"));
  const preset = Object.fromEntries(["happy", "aa", "lookUp", "lookDown", "lookLeft", "lookRight"].map((n) => [n, {}]));
  json.extensions.VRMC_vrm.expressions = { preset };
  json.extensions.VRMC_vrm.lookAt = { type: "expression", offsetFromHeadBone: [0, 0.06, 0], rangeMapHorizontalInner: { inputMaxValue: 90, outputScale: 1 }, rangeMapHorizontalOuter: { inputMaxValue: 90, outputScale: 1 }, rangeMapVerticalDown: { inputMaxValue: 90, outputScale: 1 }, rangeMapVerticalUp: { inputMaxValue: 90, outputScale: 1 } };
  let text = Buffer.from(JSON.stringify(json), "utf8");
  text = Buffer.concat([text, Buffer.alloc((4 - (text.length % 4)) % 4, 0x20)]);
  const rest = glb.subarray(20 + jsonLength);
  const header = Buffer.alloc(20);
  header.writeUInt32LE(0x46546c67, 0);
  header.writeUInt32LE(2, 4);
  header.writeUInt32LE(20 + text.length + rest.length, 8);
  header.writeUInt32LE(text.length, 12);
  header.writeUInt32LE(0x4e4f534a, 16);
  return Buffer.concat([header, text, rest]);
}

/** A glTF binary with one box mesh and no skeleton, written by three's GLTFExporter here. */
async function cubeGlb(): Promise<Buffer> {
  const THREE = await import("three");
  const { GLTFExporter } = await import("three/examples/jsm/exporters/GLTFExporter.js");
  installFileReaderShim();
  const scene = new THREE.Scene();
  scene.add(new THREE.Mesh(new THREE.BoxGeometry(1, 1, 1), new THREE.MeshStandardMaterial()));
  const out = await new GLTFExporter().parseAsync(scene, { binary: true });
  return Buffer.from(out as ArrayBuffer);
}
