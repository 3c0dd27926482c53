// The settled stage in three.js: the GLB of the current version on a ground with shadows, orbit
// controls, picking, dragging an object over its support and turning it with the transform gizmo.
// avdtc is Z-up with the viewer at −Y; the GLB is glTF's Y-up: avdtc (x, y, z) = glTF (x, −z, y).
import * as THREE from "three";
import { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { TransformControls } from "three/examples/jsm/controls/TransformControls.js";

export const toAvdt = (v) => [v.x, -v.z, v.y];

export function createView(canvas, { onPick, onPin }) {
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  renderer.shadowMap.enabled = true;
  renderer.shadowMap.type = THREE.PCFSoftShadowMap;
  renderer.outputColorSpace = THREE.SRGBColorSpace;

  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xdfe6ee);
  const camera = new THREE.PerspectiveCamera(45, 1, 0.05, 500);
  camera.position.set(0, 6, 10);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8d8a80, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 2.2);
  sun.castShadow = true;
  sun.shadow.mapSize.set(2048, 2048);
  sun.shadow.bias = -0.0005;
  scene.add(sun, sun.target);

  const groundMat = new THREE.MeshStandardMaterial({ color: 0xc9c6bb, roughness: 1 });
  const ground = new THREE.Mesh(new THREE.PlaneGeometry(1, 1), groundMat);
  ground.rotation.x = -Math.PI / 2;
  ground.receiveShadow = true;
  ground.name = "ground";
  scene.add(ground);
  let grid = null;

  const orbit = new OrbitControls(camera, canvas);
  orbit.enableDamping = false;
  const gizmo = new TransformControls(camera, canvas);
  // The gizmo turns about the vertical (glTF's Y) or moves over the floor plane (X and Z); a pin
  // moves an object on its support, so the height is the support's, not the gizmo's.
  function setMode(mode) {
    gizmo.setMode(mode);
    gizmo.showX = mode === "translate";
    gizmo.showY = mode !== "translate";
    gizmo.showZ = mode === "translate";
  }
  setMode("rotate");
  gizmo.setSpace("world");
  scene.add(gizmo.getHelper ? gizmo.getHelper() : gizmo);
  gizmo.addEventListener("dragging-changed", (e) => {
    orbit.enabled = !e.value;
    if (!e.value && selected) pin(selected);
  });

  let stage = null; // the loaded glTF scene
  let nodes = new Map(); // instance key ("apple#2") → node
  let selected = null;
  let framed = false;
  const box = new THREE.BoxHelper(undefined, 0xff6a00);
  box.visible = false;
  scene.add(box);
  const loader = new GLTFLoader();

  function resize() {
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (canvas.width !== Math.floor(w * renderer.getPixelRatio()) || canvas.height !== Math.floor(h * renderer.getPixelRatio())) {
      renderer.setSize(w, h, false);
      camera.aspect = w / Math.max(h, 1);
      camera.updateProjectionMatrix();
    }
  }

  function frame(bounds) {
    const size = bounds.getSize(new THREE.Vector3());
    const centre = bounds.getCenter(new THREE.Vector3());
    const r = Math.max(size.length() / 2, 1);
    camera.position.set(centre.x, centre.y + r * 1.1, centre.z + r * 2.0);
    orbit.target.copy(centre);
    orbit.update();
  }

  // The shadow camera covers the stage and no more, so its map stays sharp at any scene size.
  function fitLights(bounds, groundSize) {
    const centre = bounds.getCenter(new THREE.Vector3());
    const r = Math.max(bounds.getSize(new THREE.Vector3()).length() / 2, 1);
    sun.position.set(centre.x - r * 0.6, centre.y + r * 2.0, centre.z + r * 1.2);
    sun.target.position.copy(centre);
    const cam = sun.shadow.camera;
    cam.left = -r * 1.2; cam.right = r * 1.2; cam.top = r * 1.2; cam.bottom = -r * 1.2;
    cam.near = 0.1; cam.far = r * 6;
    cam.updateProjectionMatrix();
    const [gx, gy] = groundSize || [r * 4, r * 4];
    ground.scale.set(gx, gy, 1);
    if (grid) scene.remove(grid);
    grid = new THREE.GridHelper(Math.max(gx, gy), Math.round(Math.max(gx, gy)), 0x9a978c, 0xb4b1a6);
    grid.position.y = 0.001;
    scene.add(grid);
  }

  function instanceOf(obj) {
    while (obj && !nodes.has(obj.name)) obj = obj.parent;
    return obj;
  }

  function select(key) {
    const node = key == null ? null : nodes.get(key) || null;
    selected = node;
    if (node) {
      box.setFromObject(node);
      box.visible = true;
      gizmo.attach(node);
    } else {
      box.visible = false;
      gizmo.detach();
    }
    redraw();
  }

  function pin(node) {
    const yaw = new THREE.Euler().setFromQuaternion(node.quaternion, "YXZ").y * 180 / Math.PI;
    onPin(node.name, toAvdt(node.position), yaw);
  }

  // Dragging an object: it slides over the horizontal plane at its own height (its support).
  const ray = new THREE.Raycaster();
  const pointer = new THREE.Vector2();
  let drag = null;
  function setPointer(e) {
    const r = canvas.getBoundingClientRect();
    pointer.set(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
    ray.setFromCamera(pointer, camera);
  }
  canvas.addEventListener("pointerdown", (e) => {
    if (e.button !== 0 || gizmo.dragging || gizmo.axis) return;
    setPointer(e);
    const hit = stage ? ray.intersectObject(stage, true)[0] : null;
    const node = hit ? instanceOf(hit.object) : null;
    select(node ? node.name : null);
    onPick(node ? node.name : null);
    if (!node) return;
    const plane = new THREE.Plane(new THREE.Vector3(0, 1, 0), -hit.point.y);
    drag = { node, plane, offset: node.position.clone().sub(hit.point), start: node.position.clone(), moved: false };
    orbit.enabled = false;
    canvas.setPointerCapture(e.pointerId);
  });
  canvas.addEventListener("pointermove", (e) => {
    if (!drag) return;
    setPointer(e);
    const p = new THREE.Vector3();
    if (!ray.ray.intersectPlane(drag.plane, p)) return;
    const next = p.add(drag.offset);
    drag.node.position.set(next.x, drag.start.y, next.z);
    drag.moved = drag.moved || next.distanceTo(drag.start) > 0.005;
    box.setFromObject(drag.node);
    redraw();
  });
  const endDrag = (e) => {
    if (!drag) return;
    const { node, moved } = drag;
    drag = null;
    orbit.enabled = true;
    if (canvas.hasPointerCapture(e.pointerId)) canvas.releasePointerCapture(e.pointerId);
    if (moved) pin(node);
  };
  canvas.addEventListener("pointerup", endDrag);
  canvas.addEventListener("pointercancel", endDrag);

  // Drawn on demand, not in a loop: an idle page costs nothing (on a machine without a GPU a
  // frame is a few tens of milliseconds of CPU).
  let queued = false;
  function render() {
    queued = false;
    resize();
    if (selected) box.setFromObject(selected);
    renderer.render(scene, camera);
  }
  function redraw() {
    if (!queued) {
      queued = true;
      requestAnimationFrame(render);
    }
  }
  orbit.addEventListener("change", redraw);
  gizmo.addEventListener("change", redraw);
  window.addEventListener("resize", redraw);
  new ResizeObserver(redraw).observe(canvas);
  redraw();

  return {
    // Load the GLB of a version; the previous stage stays until the new one is ready.
    load(url, groundSize) {
      return new Promise((resolve, reject) => {
        loader.load(url, (gltf) => {
          const keep = selected ? selected.name : null;
          if (stage) scene.remove(stage);
          stage = gltf.scene;
          nodes = new Map();
          stage.traverse((o) => {
            if (o.isMesh) {
              o.castShadow = true;
              o.receiveShadow = true;
            }
            if (o.userData && o.userData["avdt:object"] !== undefined) {
              // an instance node: its glTF name is the mangled id (export/names.py); the page keys it
              // by the exact object id and instance number that its extras carry
              o.name = `${o.userData["avdt:object"]}#${o.userData["avdt:instance"]}`;
              nodes.set(o.name, o);
            }
          });
          scene.add(stage);
          const bounds = new THREE.Box3().setFromObject(stage);
          if (bounds.isEmpty()) bounds.set(new THREE.Vector3(-1, 0, -1), new THREE.Vector3(1, 1, 1));
          fitLights(bounds, groundSize);
          if (!framed) {
            frame(bounds);
            framed = true;
          }
          select(keep && nodes.has(keep) ? keep : null);
          redraw();
          resolve(nodes.size);
        }, undefined, reject);
      });
    },
    select,
    setMode,
    keys: () => [...nodes.keys()],
    // The gizmo's handle under the pointer ("Y": the ring that turns the object), or null.
    gizmoAxis: () => gizmo.axis,
    // Where an instance appears on the canvas, in CSS pixels of the page (for tests and tools).
    screenOf(key) {
      const node = nodes.get(key);
      if (!node) return null;
      const b = new THREE.Box3().setFromObject(node);
      const c = b.getCenter(new THREE.Vector3());
      c.y = b.max.y - (b.max.y - b.min.y) * 0.25;
      const p = c.project(camera);
      const r = canvas.getBoundingClientRect();
      return { x: r.left + (p.x + 1) / 2 * r.width, y: r.top + (1 - p.y) / 2 * r.height };
    },
  };
}
