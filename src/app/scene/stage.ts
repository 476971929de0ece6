/** Lights and the ground grid: the fixed part of the scene. */
import * as THREE from "three";

export const BACKGROUND = 0x20242c;

export function createStage(scene: THREE.Scene): void {
  scene.background = new THREE.Color(BACKGROUND);
  scene.add(new THREE.HemisphereLight(0xdfe8ff, 0x3a3430, 1.4));
  const key = new THREE.DirectionalLight(0xffffff, 2.2);
  key.position.set(1.5, 3, 2.5);
  scene.add(key);
  const rim = new THREE.DirectionalLight(0x9fb8ff, 0.9);
  rim.position.set(-2, 2, -2);
  scene.add(rim);
  const grid = new THREE.GridHelper(6, 24, 0x5b6270, 0x363b46);
  grid.name = "grid";
  scene.add(grid);
}
