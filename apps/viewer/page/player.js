// The 3-D player of `multibody-sim run --html`: reads the run from the
// page's JSON data block (never as markup: every name goes in through
// textContent), draws the bodies with three.js and plays the frames, with
// the energy error and the constraint residual plotted below. Sets
// data-frames and data-ready on <body> once the first frame is drawn, and
// writes any error into #errors; tests read these (tests/browser/).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const errors = document.getElementById('errors');
function report(message) {
  errors.textContent += message + '\n';
  document.body.dataset.error = 'true';
}
window.addEventListener('error', (e) => report('error: ' + e.message));
window.addEventListener('unhandledrejection', (e) => report('error: ' + e.reason));

function text(id, value) {
  document.getElementById(id).textContent = value;
}

function makeGeometry(v) {
  const [a, b, c] = v.size;
  switch (v.shape) {
    case 'box': return new THREE.BoxGeometry(a, b, c);
    case 'sphere': return new THREE.SphereGeometry(a, 24, 16);
    case 'cylinder': return new THREE.CylinderGeometry(a, a, b, 24).rotateX(Math.PI / 2);
    case 'capsule': return new THREE.CapsuleGeometry(a, b, 6, 16).rotateX(Math.PI / 2);
    case 'mesh': {
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.Float32BufferAttribute(v.positions, 3));
      g.setIndex(v.indices);
      g.computeVertexNormals();
      return g;
    }
    default: throw new Error('unknown visual shape ' + JSON.stringify(v.shape));
  }
}

function makeVisual(v) {
  const [r, g, b, a] = v.colour;
  const material = new THREE.MeshStandardMaterial({
    color: new THREE.Color().setRGB(r, g, b, THREE.SRGBColorSpace),
    roughness: 0.6, metalness: 0.1,
    // A stand-in for a mesh that was not found is see-through.
    transparent: a < 1 || Boolean(v.placeholder), opacity: v.placeholder ? 0.55 * a : a,
    depthWrite: a === 1 && !v.placeholder,
    side: v.shape === 'mesh' ? THREE.DoubleSide : THREE.FrontSide,
  });
  const mesh = new THREE.Mesh(makeGeometry(v), material);
  mesh.position.fromArray(v.p);
  mesh.quaternion.set(v.q[1], v.q[2], v.q[3], v.q[0]);
  return mesh;
}

function triad(size) {
  const positions = [0, 0, 0, size, 0, 0, 0, 0, 0, 0, size, 0, 0, 0, 0, 0, 0, size];
  const colours = [1, 0, 0, 1, 0, 0, 0, 0.7, 0, 0, 0.7, 0, 0, 0, 1, 0, 0, 1];
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
  g.setAttribute('color', new THREE.Float32BufferAttribute(colours, 3));
  return new THREE.LineSegments(g, new THREE.LineBasicMaterial({ vertexColors: true, depthTest: false }));
}

// A log-scale plot of one series against time with a cursor.
class Plot {
  constructor(canvas, title, unit, t, values, colour) {
    this.canvas = canvas; this.title = title; this.unit = unit;
    this.t = t; this.values = values; this.colour = colour;
    const positive = values.filter((x) => x > 0);
    const hi = positive.length ? Math.max(...positive) : 1e-15;
    const lo = positive.length ? Math.min(...positive) : 1e-16;
    this.top = Math.ceil(Math.log10(hi) + 0.01);
    this.bottom = Math.min(Math.floor(Math.log10(lo)), this.top - 1);
  }
  draw(cursorTime) {
    const c = this.canvas, dpr = window.devicePixelRatio || 1;
    const w = c.clientWidth, h = c.clientHeight;
    if (c.width !== Math.round(w * dpr) || c.height !== Math.round(h * dpr)) {
      c.width = Math.round(w * dpr); c.height = Math.round(h * dpr);
    }
    const g = c.getContext('2d');
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.clearRect(0, 0, w, h);
    g.fillStyle = '#fff'; g.fillRect(0, 0, w, h);
    const L = 62, R = 12, T = 24, B = 32, pw = w - L - R, ph = h - T - B;
    if (pw < 20 || ph < 20) return;
    const t0 = this.t[0], t1 = this.t[this.t.length - 1] || 1;
    const X = (t) => L + (pw * (t - t0)) / (t1 - t0 || 1);
    const Y = (v) => T + (ph * (this.top - Math.log10(v))) / (this.top - this.bottom);
    g.strokeStyle = '#ddd'; g.fillStyle = '#444'; g.font = '11px system-ui, sans-serif';
    g.textAlign = 'right'; g.textBaseline = 'middle';
    const step = Math.max(1, Math.ceil((this.top - this.bottom) / 6));
    for (let e = this.bottom; e <= this.top; e += step) {
      g.beginPath(); g.moveTo(L, Y(10 ** e)); g.lineTo(L + pw, Y(10 ** e)); g.stroke();
      g.fillText('1e' + e, L - 4, Y(10 ** e));
    }
    g.textAlign = 'center'; g.textBaseline = 'top';
    for (let k = 0; k <= 5; ++k) {
      const t = t0 + ((t1 - t0) * k) / 5;
      g.fillText(t.toPrecision(3), X(t), T + ph + 4);
    }
    g.fillText('t (s)', L + pw / 2, T + ph + 17);
    g.font = '600 12px system-ui, sans-serif'; g.textAlign = 'left';
    g.fillText(this.title + ' (' + this.unit + ')', L, 5);
    g.strokeStyle = '#999'; g.strokeRect(L, T, pw, ph);
    g.save(); g.beginPath(); g.rect(L, T, pw, ph); g.clip();
    g.strokeStyle = this.colour; g.lineWidth = 1.5; g.beginPath();
    let pen = false;
    for (let i = 0; i < this.t.length; ++i) {
      const v = this.values[i];
      if (!(v > 0)) { pen = false; continue; }
      if (pen) g.lineTo(X(this.t[i]), Y(v)); else g.moveTo(X(this.t[i]), Y(v));
      pen = true;
    }
    g.stroke();
    g.strokeStyle = '#c33'; g.lineWidth = 1; g.beginPath();
    g.moveTo(X(cursorTime), T); g.lineTo(X(cursorTime), T + ph); g.stroke();
    g.restore();
  }
}

function start() {
  const dataNode = document.getElementById('hamilton-data');
  if (!dataNode) throw new Error('the page holds no run data');
  const data = JSON.parse(dataNode.textContent);
  const frames = data.frames.t.length;
  const nb = data.bodies.length;
  document.title = data.model.name + ' - multibody-sim player';
  text('title', data.model.name);
  const run = data.run;
  text('subtitle', `${run.scheme}, dt ${run.dt} s, ${run.duration} s; ${frames} frames, every ${run.frame_stride} steps` +
    (run.failure ? `\nthe run failed: ${run.failure}` : ''));
  if (run.failure) report('the simulation failed: ' + run.failure);

  const canvas = document.getElementById('scene');
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    throw new Error('WebGL is not available in this browser: ' + e.message);
  }
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf4f4f2);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x666666, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.8);
  sun.position.set(1, -2, 3);
  scene.add(sun);

  const L = data.scale;
  const helpers = new THREE.Group();
  const grid = new THREE.GridHelper(10 * L, 20, 0x999999, 0xcccccc);
  grid.rotation.x = Math.PI / 2;  // the world's z is up
  helpers.add(grid, new THREE.AxesHelper(0.4 * L));
  scene.add(helpers);

  const world = new THREE.Group();
  for (const v of data.world) world.add(makeVisual(v));
  scene.add(world);
  const bodies = data.bodies.map((b) => {
    const group = new THREE.Group();
    for (const v of b.visuals) group.add(makeVisual(v));
    scene.add(group);
    return group;
  });
  const jointFrames = new THREE.Group();
  const jointObjects = data.joints.map((j) => {
    const t = triad(0.12 * L);
    t.position.fromArray(j.p);
    t.quaternion.set(j.q[1], j.q[2], j.q[3], j.q[0]);
    (j.body >= 0 ? bodies[j.body] : jointFrames).add(t);
    return t;
  });
  scene.add(jointFrames);

  const labels = document.getElementById('labels');
  const labelled = [];
  data.bodies.forEach((b, i) => labelled.push({ name: b.name, object: bodies[i], at: new THREE.Vector3().fromArray(b.com) }));
  data.joints.forEach((j, i) => labelled.push({ name: j.name, object: jointObjects[i], at: new THREE.Vector3() }));
  for (const l of labelled) {
    l.div = document.createElement('div');
    l.div.textContent = l.name;
    labels.appendChild(l.div);
  }

  const camera = new THREE.PerspectiveCamera(40, 1, L / 200, L * 200);
  camera.up.set(0, 0, 1);
  // Frame what the run covers: the bodies' shapes at up to 40 frames, and the world's.
  const box = new THREE.Box3();
  const placeAt = (f) => {
    const p = data.frames.poses;
    for (let i = 0; i < nb; ++i) {
      const k = 7 * (f * nb + i);
      bodies[i].position.set(p[k], p[k + 1], p[k + 2]);
      bodies[i].quaternion.set(p[k + 4], p[k + 5], p[k + 6], p[k + 3]);
    }
  };
  for (let f = 0; f < frames; f += Math.max(1, Math.floor(frames / 40))) {
    placeAt(f);
    for (const b of bodies) {
      b.updateMatrixWorld(true);
      box.expandByObject(b);
    }
  }
  world.updateMatrixWorld(true);
  box.expandByObject(world);
  if (box.isEmpty()) box.set(new THREE.Vector3(-L, -L, -L), new THREE.Vector3(L, L, L));
  const centre = box.getCenter(new THREE.Vector3());
  const radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 0.5 * L);
  // A sphere of that radius fills the 40 degree view from 2.9 radii; the box's corners rarely matter.
  camera.position.copy(centre).add(new THREE.Vector3(0.55, -1.5, 0.75).normalize().multiplyScalar(radius * 2.3));
  // The grid: 20 cells of a round size, about twice the scene across.
  const cell = 10 ** Math.round(Math.log10(radius / 5));
  grid.scale.setScalar((20 * cell) / (10 * L));
  grid.position.set(Math.round(centre.x / cell) * cell, Math.round(centre.y / cell) * cell, 0);
  const controls = new OrbitControls(camera, canvas);
  controls.target.copy(centre);
  controls.update();

  const plotT = data.series.t;
  const plots = [
    new Plot(document.getElementById('plot-energy'), '|E - E0 + dissipated - supplied| / E scale (|dE| when nothing works), largest since the previous frame', 'relative', plotT, data.series.energy, '#1f5fa8'),
    new Plot(document.getElementById('plot-constraint'), 'largest constraint residual |g|', 'm', plotT, data.series.constraint, '#2a8a3a'),
  ];

  let frame = 0, playing = true, clock = 0, last = performance.now();
  const slider = document.getElementById('slider');
  slider.max = String(frames - 1);
  const play = document.getElementById('play');
  play.addEventListener('click', () => { playing = !playing; play.textContent = playing ? 'Pause' : 'Play'; last = performance.now(); });
  slider.addEventListener('input', () => { setFrame(Number(slider.value)); playing = false; play.textContent = 'Play'; });
  const speed = document.getElementById('speed');
  const toggle = (id, apply) => { const box = document.getElementById(id); box.addEventListener('change', () => apply(box.checked)); apply(box.checked); };
  toggle('show-joints', (on) => jointObjects.forEach((o) => { o.visible = on; }));
  toggle('show-labels', (on) => { labels.style.display = on ? '' : 'none'; });
  toggle('show-grid', (on) => { helpers.visible = on; });

  function setFrame(f) {
    frame = Math.max(0, Math.min(frames - 1, f));
    clock = data.frames.t[frame] - data.frames.t[0];
    placeAt(frame);
    slider.value = String(frame);
    text('time', 't = ' + data.frames.t[frame].toFixed(3) + ' s');
  }

  function resize() {
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (canvas.width !== Math.round(w * renderer.getPixelRatio()) || canvas.height !== Math.round(h * renderer.getPixelRatio())) {
      renderer.setSize(w, h, false);
      camera.aspect = w / Math.max(h, 1);
      camera.updateProjectionMatrix();
    }
  }

  function render() {
    resize();
    renderer.render(scene, camera);
    if (labels.style.display !== 'none') {
      const w = canvas.clientWidth, h = canvas.clientHeight;
      for (const l of labelled) {
        const v = l.object.localToWorld(l.at.clone()).project(camera);
        l.div.style.left = ((v.x + 1) / 2) * w + 'px';
        l.div.style.top = ((1 - v.y) / 2) * h + 'px';
        l.div.style.visibility = l.object.visible && v.z < 1 ? 'visible' : 'hidden';
      }
    }
    for (const plot of plots) plot.draw(data.frames.t[frame]);
  }

  function tick(now) {
    if (playing && frames > 1) {
      clock += ((now - last) / 1000) * Number(speed.value);
      const span = data.frames.t[frames - 1] - data.frames.t[0];
      if (clock > span) clock = 0;
      let f = frame;
      while (f + 1 < frames && data.frames.t[f + 1] - data.frames.t[0] <= clock) ++f;
      if (data.frames.t[f] - data.frames.t[0] > clock) f = 0;
      const c = clock;
      setFrame(f);
      clock = c;
    }
    last = now;
    render();
    requestAnimationFrame(tick);
  }

  // For tests and scripts: the scene graph read back, and pixels as drawn.
  window.hamiltonPlayer = {
    frames,
    bodyNames: data.bodies.map((b) => b.name),
    pause() { playing = false; play.textContent = 'Play'; },
    seek(f) { setFrame(f); render(); },
    // The world position of body i's point at body-frame `local` (default: its origin).
    bodyPoint(i, local = [0, 0, 0]) {
      bodies[i].updateMatrixWorld(true);
      return bodies[i].localToWorld(new THREE.Vector3().fromArray(local)).toArray();
    },
    bodyAxes(i) {
      bodies[i].updateMatrixWorld(true);
      return new THREE.Matrix3().setFromMatrix4(bodies[i].matrixWorld).toArray();  // column-major
    },
    // Where a world point is drawn, in CSS pixels from the canvas's top left.
    project(point) {
      const v = new THREE.Vector3().fromArray(point).project(camera);
      return [((v.x + 1) / 2) * canvas.clientWidth, ((1 - v.y) / 2) * canvas.clientHeight];
    },
    // The colour drawn at CSS pixel (x, y), as 0-255 RGBA.
    pixel(x, y) {
      const gl = renderer.getContext(), r = renderer.getPixelRatio();
      const out = new Uint8Array(4);
      gl.readPixels(Math.round(x * r), Math.round(canvas.height - 1 - y * r), 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, out);
      return Array.from(out);
    },
  };

  setFrame(0);
  render();
  requestAnimationFrame(() => {
    document.body.dataset.frames = String(frames);
    document.body.dataset.ready = 'true';
  });
  last = performance.now();
  requestAnimationFrame(tick);
}

try {
  start();
} catch (e) {
  report('error: ' + (e && e.message ? e.message : e));
}
