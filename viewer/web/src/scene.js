// The workcell in three.js, built from the record's scene: a group per arm link and per scene object, each
// holding its shapes (primitives, and the collision meshes the simulation collided) at their origins; planned tcp
// paths as lines. World frame z up, metres.
import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";

// Colours chosen far apart in hue, so a screenshot tells the parts apart (the browser test reads pixels).
export const COLORS = {
  link: 0x9aa3ad,
  tool: 0x4a4f57,
  finger: 0x1f4fbf,
  object: 0xe0301e,
  table: 0xb08850,
  obstacle: 0x6f8fa0,
  path: 0x18a558,
  activePath: 0xf5b700,
};

function applyPose(object3d, p) {
  object3d.position.set(p[0], p[1], p[2]);
  object3d.quaternion.set(p[3], p[4], p[5], p[6]);
}

// A collision mesh (or its convex hull) of the record's scene.meshes, built once however many shapes draw it.
function meshGeometry(mesh) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute("position", new THREE.Float32BufferAttribute(mesh.vertices, 3));
  geometry.setIndex(mesh.triangles);
  geometry.computeVertexNormals();
  return geometry;
}

function shapeMesh(shape, color, meshes) {
  let geometry;
  if (shape.type === "mesh") {
    geometry = meshes[shape.mesh];
  } else if (shape.type === "box") {
    geometry = new THREE.BoxGeometry(shape.size[0], shape.size[1], shape.size[2]);
  } else if (shape.type === "cylinder") {
    // three.js cylinders run along y; URDF and ODE ones along z.
    geometry = new THREE.CylinderGeometry(shape.radius, shape.radius, shape.length, 32);
    geometry.rotateX(Math.PI / 2);
  } else {
    geometry = new THREE.SphereGeometry(shape.radius, 32, 16);
  }
  const mesh = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({ color, roughness: 0.6, metalness: 0.1 }));
  mesh.castShadow = false;
  return mesh;
}

function linkColor(link) {
  if (link.finger) return COLORS.finger;
  return link.name === "tool0" ? COLORS.tool : COLORS.link;
}

function objectColor(object) {
  if (object.dynamic) return COLORS.object;
  return /Table|Workstation|Location|Spot|Shelf/i.test(object.label) ? COLORS.table : COLORS.obstacle;
}

export class WorkcellScene {
  constructor(canvas, record) {
    this.record = record;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(1);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xf4f6f8);
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.01, 50);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.addEventListener("change", () => this.render());

    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.4);
    sun.position.set(1.5, -1, 3);
    this.scene.add(sun);
    const grid = new THREE.GridHelper(4, 40, 0xc0c6cc, 0xdde1e5);
    grid.rotateX(Math.PI / 2);
    grid.position.z = -0.001;
    this.scene.add(grid);

    const scene = record.scene;
    this.meshes = (scene.meshes || []).map(meshGeometry);  // records before meshes were drawn have none
    this.links = scene.links.map((link) => this.addBody(link.name, link.shapes, linkColor(link)));
    this.objects = new Map();
    for (const object of scene.objects) {
      // An object's shape pose is where it starts; the group carries the pose, the mesh sits at its centre.
      const group = this.addBody(object.label, [{ ...object.shape, pose: [0, 0, 0, 0, 0, 0, 1] }], objectColor(object));
      applyPose(group, object.shape.pose);
      this.objects.set(object.id, group);
    }
    this.paths = record.trajectories.map((p) => this.addPath(p.tcp_path));
    this.fingers = scene.links.map((l, i) => (l.finger ? this.links[i] : null)).filter(Boolean);
    this.viewName = "overview";
  }

  addBody(name, shapes, color) {
    const group = new THREE.Group();
    group.name = name;
    for (const shape of shapes) {
      const mesh = shapeMesh(shape, color, this.meshes);
      if (shape.type === "mesh") mesh.userData.mesh = shape.mesh;  // for the tests: which record mesh it draws
      applyPose(mesh, shape.pose);
      group.add(mesh);
    }
    this.scene.add(group);
    return group;
  }

  addPath(points) {
    const geometry = new THREE.BufferGeometry().setFromPoints(points.map((p) => new THREE.Vector3(p[0], p[1], p[2])));
    const line = new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: COLORS.path }));
    this.scene.add(line);
    return line;
  }

  /** Puts every body where the state says and highlights the active plan. */
  show(state, activePath) {
    state.links.forEach((p, i) => applyPose(this.links[i], p));
    for (const [id, p] of Object.entries(state.objects)) if (this.objects.has(id)) applyPose(this.objects.get(id), p);
    if (this.viewName === "gripper") this.view("gripper"); // the close-up follows the gripper
    this.paths.forEach((line, i) => {
      line.material.color.setHex(i === activePath ? COLORS.activePath : COLORS.path);
      line.material.linewidth = i === activePath ? 3 : 1;
    });
    this.render();
  }

  /**
   * "overview": the whole workcell from the front and above. "gripper": close to the fingers, looking across
   * the direction they close in (so both fingers and what is between them are in view).
   */
  view(name) {
    this.viewName = name;
    if (name === "gripper" && this.fingers.length === 2) {
      this.scene.updateMatrixWorld(true);
      const a = this.fingers[0].getWorldPosition(new THREE.Vector3());
      const b = this.fingers[1].getWorldPosition(new THREE.Vector3());
      const centre = a.clone().add(b).multiplyScalar(0.5);
      const across = b.clone().sub(a).setZ(0);
      const side = new THREE.Vector3(-across.y, across.x, 0).normalize();
      if (side.lengthSq() < 0.5) side.set(0, -1, 0);
      if (side.y > 0) side.negate(); // from the front of the workcell, unless something is in the way
      const lift = new THREE.Vector3(0, 0, 0.12);
      const eye = (direction) => centre.clone().addScaledVector(direction, 0.45).add(lift);
      if (this.blocked(centre, eye(side))) side.negate();
      this.controls.target.copy(centre);
      this.camera.position.copy(eye(side));
    } else {
      this.controls.target.set(0.45, 0.0, 0.1);
      this.camera.position.set(0.9, -1.6, 1.1);
    }
    this.controls.update();
  }

  /** Whether a static scene object (a wall, a table) lies between `from` and `to`. */
  blocked(from, to) {
    const statics = this.record.scene.objects.filter((o) => !o.dynamic).map((o) => this.objects.get(o.id));
    const direction = to.clone().sub(from);
    const ray = new THREE.Raycaster(from, direction.clone().normalize(), 0, direction.length());
    return ray.intersectObjects(statics, true).length > 0;
  }

  resize(width, height) {
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / Math.max(1, height);
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }

  /** Where a world point lands on the canvas, in CSS pixels from the canvas' top left (and whether in view). */
  project(v) {
    const p = v.clone().project(this.camera);
    const canvas = this.renderer.domElement;
    return { x: ((p.x + 1) / 2) * canvas.clientWidth, y: ((1 - p.y) / 2) * canvas.clientHeight, visible: Math.abs(p.z) <= 1 };
  }

  /** Every shape drawn as one of the record's meshes: its link, its mesh, its triangles, its bounding box's centre. */
  drawnMeshes() {
    const drawn = [];
    for (const group of this.links)
      for (const child of group.children) {
        if (child.userData.mesh === undefined) continue;
        child.updateWorldMatrix(true, false);
        child.geometry.computeBoundingBox();
        const centre = child.geometry.boundingBox.getCenter(new THREE.Vector3()).applyMatrix4(child.matrixWorld);
        drawn.push({ link: group.name, mesh: child.userData.mesh, triangles: child.geometry.index.count / 3, centre });
      }
    return drawn;
  }

  worldPosition(object3d) {
    object3d.updateWorldMatrix(true, true);
    // The centre of the first shape: the finger's pad, the cup's body (not the link frame).
    return (object3d.children[0] || object3d).getWorldPosition(new THREE.Vector3());
  }
}
