// The 3D view, loaded only when opened (three.js is not in the first download): the axes, a
// letter F before (grey) and after (blue) the transformation, the transformed points, and the
// axis through P1 and P2 or the pivot when the panel has one. Orbit with the mouse.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { t } from './i18n.js';

function letterF() {
  // An F in the xy-plane, made of three boxes, so that any turn or mirror is visible.
  const group = new THREE.Group();
  const parts = [
    [0.2, 1.6, 0.2, 0.1, 0.8, 0],
    [0.9, 0.2, 0.2, 0.55, 1.5, 0],
    [0.6, 0.2, 0.2, 0.4, 0.9, 0],
  ];
  for (const [w, h, d, x, y, z] of parts) {
    const mesh = new THREE.Mesh(new THREE.BoxGeometry(w, h, d));
    mesh.position.set(x, y, z);
    group.add(mesh);
  }
  return group;
}

function paint(group, color, opacity) {
  group.traverse((o) => {
    if (o.isMesh) o.material = new THREE.MeshStandardMaterial({ color, transparent: opacity < 1, opacity });
  });
}

/** An axis name drawn where its axis ends (a sprite: it faces the camera). */
function axisLabel(text, color, at) {
  const c = document.createElement('canvas');
  c.width = 64;
  c.height = 64;
  const g = c.getContext('2d');
  g.fillStyle = color;
  g.font = 'italic bold 44px serif';
  g.textAlign = 'center';
  g.textBaseline = 'middle';
  g.fillText(text, 32, 34);
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: new THREE.CanvasTexture(c), depthTest: false }));
  sprite.position.set(...at);
  sprite.scale.set(0.6, 0.6, 0.6);
  return sprite;
}

export class View3D {
  constructor(container) {
    this.container = container;
    const canvas = document.createElement('canvas');
    canvas.setAttribute('aria-label', t('3D view of the transformation: grey before, blue after; arrow keys turn it'));
    canvas.setAttribute('role', 'img');
    canvas.tabIndex = 0;
    container.append(canvas);
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true });
    this.renderer.setPixelRatio(Math.min(2, window.devicePixelRatio || 1));
    this.scene = new THREE.Scene();
    const dark = window.matchMedia && window.matchMedia('(prefers-color-scheme: dark)').matches;
    this.scene.background = new THREE.Color(dark ? 0x15181c : 0xf7f7f5);
    this.camera = new THREE.PerspectiveCamera(45, 4 / 3, 0.1, 200);
    this.camera.position.set(6, 5, 8);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.addEventListener('change', () => this.draw());
    this.scene.add(new THREE.AmbientLight(0xffffff, 0.7));
    const sun = new THREE.DirectionalLight(0xffffff, 0.8);
    sun.position.set(3, 5, 4);
    this.scene.add(sun, new THREE.AxesHelper(3), new THREE.GridHelper(10, 10, 0x888888, 0xcccccc));
    // The axes named as in the lecture (x red, y green, z blue, as AxesHelper draws them).
    this.scene.add(axisLabel('x', '#e53935', [3.4, 0, 0]), axisLabel('y', '#43a047', [0, 3.4, 0]), axisLabel('z', '#1e88e5', [0, 0, 3.4]));
    // The keyboard turns the view as the mouse does: ← → about the vertical, ↑ ↓ over the top.
    canvas.addEventListener('keydown', (e) => {
      const turns = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };
      const t = turns[e.key];
      if (!t) return;
      e.preventDefault();
      const offset = this.camera.position.clone().sub(this.controls.target);
      const s = new THREE.Spherical().setFromVector3(offset);
      s.theta += (t[0] * Math.PI) / 18;
      s.phi = Math.min(Math.PI - 0.05, Math.max(0.05, s.phi + (t[1] * Math.PI) / 18));
      offset.setFromSpherical(s);
      this.camera.position.copy(this.controls.target).add(offset);
      this.camera.lookAt(this.controls.target);
      this.draw();
    });
    this.before = letterF();
    paint(this.before, 0x9aa4af, 0.5);
    this.after = letterF();
    paint(this.after, 0x1f5fbf, 1);
    this.after.matrixAutoUpdate = false;
    this.extras = new THREE.Group();
    this.scene.add(this.before, this.after, this.extras);
    this.resize();
  }

  resize() {
    const w = Math.min(this.container.clientWidth || 480, 640);
    this.renderer.setSize(w, Math.round(w * 0.75));
    this.camera.aspect = 4 / 3;
    this.camera.updateProjectionMatrix();
  }

  /** rows: the 4×4 result row by row; points: transformed points; line: [p1, p2]; pivot. */
  update({ rows, points = [], line, pivot }) {
    const m = new THREE.Matrix4();
    m.set(...rows.flat()); // set() takes rows, as on paper
    this.after.matrix.copy(m);
    this.after.matrixWorldNeedsUpdate = true;
    this.extras.clear();
    const dot = (p, color) => {
      const s = new THREE.Mesh(new THREE.SphereGeometry(0.08), new THREE.MeshStandardMaterial({ color }));
      s.position.set(p[0], p[1], p[2]);
      this.extras.add(s);
    };
    for (const p of points) dot(p, 0xc0392b);
    if (pivot) dot(pivot, 0x2e8b57);
    if (line) {
      const [a, b] = line.map((p) => new THREE.Vector3(...p));
      const dir = b.clone().sub(a).normalize().multiplyScalar(20);
      const geo = new THREE.BufferGeometry().setFromPoints([a.clone().sub(dir), a.clone().add(dir)]);
      this.extras.add(new THREE.Line(geo, new THREE.LineBasicMaterial({ color: 0x2e8b57 })));
      dot(line[0], 0x2e8b57);
      dot(line[1], 0x2e8b57);
    }
    this.draw();
  }

  /**
   * Interpolation: the path that the tip of the z axis follows on the unit sphere under each
   * method, the three tips at t, and the letter F turned by SLERP at t.
   */
  updatePaths(curves, t) {
    const colors = { lerp: 0xc0392b, slerp: 0x1f5fbf, squad: 0x2e8b57 };
    this.extras.clear();
    this.before.visible = false;
    if (!this.sphere) {
      this.sphere = new THREE.Mesh(new THREE.SphereGeometry(2, 24, 16), new THREE.MeshBasicMaterial({ color: 0x888888, wireframe: true, transparent: true, opacity: 0.25 }));
      this.scene.add(this.sphere);
    }
    const tip = (q) => new THREE.Vector3(0, 0, 2).applyQuaternion(new THREE.Quaternion(q[0], q[1], q[2], q[3]));
    for (const c of curves) {
      const pts = c.quats.map(tip);
      this.extras.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts), new THREE.LineBasicMaterial({ color: colors[c.method] })));
      const k = Math.round(t * (c.quats.length - 1));
      const dot = new THREE.Mesh(new THREE.SphereGeometry(0.08), new THREE.MeshStandardMaterial({ color: colors[c.method] }));
      dot.position.copy(pts[k]);
      this.extras.add(dot);
      if (c.method === 'slerp') {
        const q = c.quats[k];
        this.after.matrix.makeRotationFromQuaternion(new THREE.Quaternion(q[0], q[1], q[2], q[3]));
        this.after.matrixWorldNeedsUpdate = true;
      }
    }
    this.draw();
  }

  draw() {
    this.renderer.render(this.scene, this.camera);
  }
}
