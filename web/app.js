// uavsim live view: a foxglove.websocket.v1 client of the monitor's live
// server that draws the swarm (/uavsim/frame) in 3-D with three.js, or in a
// top-down 2-D canvas where the browser has no WebGL. Its state is in
// window.uavsim (the browser test reads it).
import * as THREE from 'three';

const params = new URLSearchParams(location.search);
const THRESHOLD_M = Number(params.get('threshold') ?? 10);
const TRAIL_POINTS = 400;
const BACKGROUND = [0x10, 0x14, 0x1c];
const COLORS = { active: 0x3380ff, avoiding: 0xff8c00, arrived: 0x33bf4d, lost: 0x808080, close: 0xff3030 };

const state = (window.uavsim = {
  connected: false, renderer: '', run: '', scenario: '', step: -1, time_s: NaN, frames: 0, agents: 0,
  markerCount: 0, closePairs: [], threshold_m: THRESHOLD_M, error: null,
  markersOnScreen: () => view.markersOnScreen(), litFraction: () => view.litFraction(),
});

// ---- drawing -----------------------------------------------------------
function statusColor(a) {
  if (a.status === 'arrived') return COLORS.arrived;
  if (a.status === 'lost') return COLORS.lost;
  return a.avoiding ? COLORS.avoiding : COLORS.active;
}

function notBackground(r, g, b) {
  return Math.abs(r - BACKGROUND[0]) + Math.abs(g - BACKGROUND[1]) + Math.abs(b - BACKGROUND[2]) > 40;
}

class View3D {
  constructor(el) {
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(1);
    this.renderer.setClearColor(new THREE.Color(`rgb(${BACKGROUND.join(',')})`));
    el.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(50, 1, 0.5, 20000);
    this.camera.up.set(0, 0, 1);
    this.scene.add(new THREE.AmbientLight(0xffffff, 0.55));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(0.4, -0.6, 1);
    this.scene.add(sun);
    this.grid = null;
    this.target = new THREE.Vector3();
    this.orbit = { azimuth: -Math.PI / 2.6, elevation: 0.75, distance: 300 };
    this.uavs = [];
    this.closeLines = new THREE.LineSegments(new THREE.BufferGeometry(),
      new THREE.LineBasicMaterial({ color: COLORS.close }));
    this.scene.add(this.closeLines);
    this.waypointGroup = new THREE.Group();
    this.scene.add(this.waypointGroup);
    this.fitted = '';
    this.resize();
    addEventListener('resize', () => this.resize());
    this.mouse(el);
  }
  resize() {
    this.renderer.setSize(innerWidth, innerHeight);
    this.camera.aspect = innerWidth / innerHeight;
    this.camera.updateProjectionMatrix();
    this.render();
  }
  mouse(el) {
    let drag = null;
    el.addEventListener('pointerdown', (e) => { drag = { x: e.clientX, y: e.clientY }; });
    addEventListener('pointerup', () => { drag = null; });
    addEventListener('pointermove', (e) => {
      if (!drag) return;
      this.orbit.azimuth -= (e.clientX - drag.x) * 0.006;
      this.orbit.elevation = Math.min(1.5, Math.max(0.05, this.orbit.elevation + (e.clientY - drag.y) * 0.006));
      drag = { x: e.clientX, y: e.clientY };
      this.render();
    });
    el.addEventListener('wheel', (e) => {
      this.orbit.distance *= Math.exp(e.deltaY * 0.001);
      this.render();
    }, { passive: true });
  }
  placeCamera() {
    const o = this.orbit;
    this.camera.position.set(
      this.target.x + o.distance * Math.cos(o.elevation) * Math.cos(o.azimuth),
      this.target.y + o.distance * Math.cos(o.elevation) * Math.sin(o.azimuth),
      this.target.z + o.distance * Math.sin(o.elevation));
    this.camera.lookAt(this.target);
  }
  // A new run: meshes for its agents, the camera fitted to its way-points.
  setup(frame) {
    for (const u of this.uavs) {
      this.scene.remove(u.mesh, u.trail, u.shell);
    }
    this.waypointGroup.clear();
    const box = new THREE.Box3();
    for (const a of frame.agents) {
      box.expandByPoint(new THREE.Vector3(a.x, a.y, a.z));
      for (const w of a.waypoints_enu_m) box.expandByPoint(new THREE.Vector3(...w));
    }
    const size = box.getSize(new THREE.Vector3());
    const extent = Math.max(size.x, size.y, size.z, 20);
    this.minRadius = extent / 75;  // small UAVs are drawn this big at least, to be seen
    box.getCenter(this.target);
    this.orbit.distance = 0.9 * extent / Math.tan((this.camera.fov * Math.PI) / 360);
    if (this.grid) this.scene.remove(this.grid);
    const step = Math.pow(10, Math.floor(Math.log10(extent / 2)));
    const cells = Math.ceil((1.3 * extent) / step);
    this.grid = new THREE.GridHelper(cells * step, cells, 0x3a4456, 0x232a36);
    this.grid.rotation.x = Math.PI / 2;
    this.grid.position.set(this.target.x, this.target.y, Math.min(0, box.min.z));
    this.scene.add(this.grid);
    this.uavs = frame.agents.map((a) => {
      const r = Math.max(a.radius_m, this.minRadius);
      const mesh = new THREE.Mesh(new THREE.SphereGeometry(r, 24, 16),
        new THREE.MeshStandardMaterial({ color: statusColor(a), roughness: 0.5 }));
      const shell = new THREE.Mesh(new THREE.SphereGeometry(a.radius_m + THRESHOLD_M / 2, 20, 12),
        new THREE.MeshBasicMaterial({ color: COLORS.close, transparent: true, opacity: 0.18, depthWrite: false }));
      shell.visible = false;
      const geometry = new THREE.BufferGeometry();
      geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(TRAIL_POINTS * 3), 3));
      geometry.setDrawRange(0, 0);
      const trail = new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: statusColor(a) }));
      trail.frustumCulled = false;
      this.scene.add(mesh, shell, trail);
      a.waypoints_enu_m.forEach((w, i) => {
        const cube = new THREE.Mesh(new THREE.BoxGeometry(1, 1, 1).scale(this.minRadius, this.minRadius, this.minRadius),
          new THREE.MeshStandardMaterial({ color: 0xffe633 }));
        cube.position.set(...w);
        cube.userData = { agent: a.id, index: i };
        this.waypointGroup.add(cube);
      });
      return { id: a.id, mesh, shell, trail, points: [] };
    });
  }
  update(frame, close) {
    if (this.fitted !== frame.run || this.uavs.length !== frame.agents.length) {
      this.setup(frame);
      this.fitted = frame.run;
    }
    const inClose = new Set(close.flatMap((p) => [p.a, p.b]));
    frame.agents.forEach((a, i) => {
      const u = this.uavs[i];
      u.mesh.position.set(a.x, a.y, a.z);
      u.mesh.material.color.setHex(statusColor(a));
      u.mesh.material.emissive.setHex(inClose.has(a.id) ? 0x661010 : 0x000000);
      u.shell.position.copy(u.mesh.position);
      u.shell.visible = inClose.has(a.id);
      const last = u.points[u.points.length - 1];
      if (!last || last[0] !== a.x || last[1] !== a.y || last[2] !== a.z) u.points.push([a.x, a.y, a.z]);
      if (u.points.length > TRAIL_POINTS) u.points.shift();
      const attr = u.trail.geometry.getAttribute('position');
      u.points.forEach((p, k) => attr.setXYZ(k, p[0], p[1], p[2]));
      attr.needsUpdate = true;
      u.trail.geometry.setDrawRange(0, u.points.length);
      u.trail.material.color.setHex(statusColor(a));
    });
    for (const cube of this.waypointGroup.children) {
      const a = frame.agents[cube.userData.agent];
      const reached = a.status === 'arrived' || cube.userData.index < a.waypoint_index;
      cube.material.color.setHex(reached ? COLORS.arrived : 0xffe633);
    }
    const seg = new Float32Array(close.length * 6);
    close.forEach((p, k) => {
      const A = frame.agents[p.a], B = frame.agents[p.b];
      seg.set([A.x, A.y, A.z, B.x, B.y, B.z], k * 6);
    });
    this.closeLines.geometry.setAttribute('position', new THREE.BufferAttribute(seg, 3));
    state.markerCount = this.uavs.filter((u) => u.mesh.visible && u.mesh.parent === this.scene).length;
    this.render();
  }
  render() {
    this.placeCamera();
    this.renderer.render(this.scene, this.camera);
  }
  pixels() {
    const gl = this.renderer.getContext();
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const px = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    return { w, h, px, flipped: true };
  }
  screenOf(u) {
    const v = u.mesh.position.clone().project(this.camera);
    return { x: (v.x + 1) / 2, y: (1 - v.y) / 2, inFront: v.z < 1 };
  }
  markersOnScreen() { return countMarkers(this, this.uavs); }
  litFraction() { return lit(this.pixels()); }
  backfill(id, points) { backfillTrail(this.uavs[id], points); }
}

// Trail points from before the page joined go in front of those it saw:
// the scene's trail up to the page's first point (the scene rounds to a
// millimetre). No overlap: the page saw more than the trail holds.
function backfillTrail(u, points) {
  if (!u || points.length === 0) return;
  const first = u.points[0];
  if (!first) return;  // no frame seen yet: the frames will draw it
  const dims = first.length;  // 3 in the 3-D view, 2 in the top-down one
  const k = points.findIndex((p) => Math.hypot(...first.map((v, i) => p[i] - v)) < 0.01);
  if (k > 0) u.points = points.slice(0, k).map((p) => p.slice(0, dims)).concat(u.points).slice(-TRAIL_POINTS);
}

class View2D {
  constructor(el) {
    this.canvas = document.createElement('canvas');
    el.appendChild(this.canvas);
    this.ctx = this.canvas.getContext('2d');
    this.uavs = [];
    this.fitted = '';
    this.resize();
    addEventListener('resize', () => this.resize());
  }
  resize() {
    this.canvas.width = innerWidth;
    this.canvas.height = innerHeight;
    if (this.frame) this.update(this.frame, this.close);
  }
  setup(frame) {
    let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
    for (const a of frame.agents) {
      for (const p of [[a.x, a.y], ...a.waypoints_enu_m]) {
        minX = Math.min(minX, p[0]); maxX = Math.max(maxX, p[0]);
        minY = Math.min(minY, p[1]); maxY = Math.max(maxY, p[1]);
      }
    }
    this.bounds = { cx: (minX + maxX) / 2, cy: (minY + maxY) / 2, extent: Math.max(maxX - minX, maxY - minY, 20) * 1.2 };
    this.uavs = frame.agents.map((a) => ({ id: a.id, points: [], pos: [a.x, a.y] }));
  }
  toScreen(x, y) {
    const s = Math.min(this.canvas.width, this.canvas.height) / this.bounds.extent;
    return [this.canvas.width / 2 + (x - this.bounds.cx) * s, this.canvas.height / 2 - (y - this.bounds.cy) * s, s];
  }
  update(frame, close) {
    this.frame = frame;
    this.close = close;
    if (this.fitted !== frame.run || this.uavs.length !== frame.agents.length) {
      this.setup(frame);
      this.fitted = frame.run;
    }
    const c = this.ctx;
    c.fillStyle = `rgb(${BACKGROUND.join(',')})`;
    c.fillRect(0, 0, this.canvas.width, this.canvas.height);
    const hex = (n) => `#${n.toString(16).padStart(6, '0')}`;
    for (const a of frame.agents) {
      for (const w of a.waypoints_enu_m) {
        const [x, y] = this.toScreen(w[0], w[1]);
        c.fillStyle = '#ffe633';
        c.fillRect(x - 4, y - 4, 8, 8);
      }
    }
    frame.agents.forEach((a, i) => {
      const u = this.uavs[i];
      u.points.push([a.x, a.y]);
      if (u.points.length > TRAIL_POINTS) u.points.shift();
      u.pos = [a.x, a.y];
      c.strokeStyle = hex(statusColor(a));
      c.beginPath();
      u.points.forEach((p, k) => { const [x, y] = this.toScreen(p[0], p[1]); k ? c.lineTo(x, y) : c.moveTo(x, y); });
      c.stroke();
    });
    c.strokeStyle = hex(COLORS.close);
    c.lineWidth = 2;
    for (const p of close) {
      const A = frame.agents[p.a], B = frame.agents[p.b];
      const [ax, ay] = this.toScreen(A.x, A.y), [bx, by] = this.toScreen(B.x, B.y);
      c.beginPath(); c.moveTo(ax, ay); c.lineTo(bx, by); c.stroke();
    }
    c.lineWidth = 1;
    for (const a of frame.agents) {
      const [x, y, s] = this.toScreen(a.x, a.y);
      c.fillStyle = hex(statusColor(a));
      c.beginPath(); c.arc(x, y, Math.max(6, a.radius_m * s), 0, 2 * Math.PI); c.fill();
    }
    state.markerCount = frame.agents.length;
  }
  pixels() {
    const d = this.ctx.getImageData(0, 0, this.canvas.width, this.canvas.height);
    return { w: d.width, h: d.height, px: d.data, flipped: false };
  }
  screenOf(u) {
    const [x, y] = this.toScreen(u.pos[0], u.pos[1]);
    return { x: x / this.canvas.width, y: y / this.canvas.height, inFront: true };
  }
  markersOnScreen() { return countMarkers(this, this.uavs); }
  litFraction() { return lit(this.pixels()); }
  backfill(id, points) { backfillTrail(this.uavs[id], points); }
}

// UAV markers whose centre is on screen and drawn there (not background).
function countMarkers(v, uavs) {
  if (v.render) v.render();
  const { w, h, px, flipped } = v.pixels();
  let n = 0;
  for (const u of uavs) {
    const s = v.screenOf(u);
    if (!s.inFront || s.x < 0 || s.x > 1 || s.y < 0 || s.y > 1) continue;
    const x = Math.min(w - 1, Math.round(s.x * (w - 1)));
    const y = Math.min(h - 1, Math.round(s.y * (h - 1)));
    const row = flipped ? h - 1 - y : y;
    const i = (row * w + x) * 4;
    if (notBackground(px[i], px[i + 1], px[i + 2])) ++n;
  }
  return n;
}

function lit({ px }) {
  let n = 0;
  for (let i = 0; i < px.length; i += 4) if (notBackground(px[i], px[i + 1], px[i + 2])) ++n;
  return n / (px.length / 4);
}

let view;
try {
  view = new View3D(document.getElementById('view'));
  state.renderer = 'webgl';
} catch (e) {
  view = new View2D(document.getElementById('view'));
  state.renderer = '2d';
  state.error = `no WebGL (${e.message}): top-down 2-D view`;
}

// ---- the HUD -----------------------------------------------------------
function closePairs(frame) {
  const out = [];
  const live = frame.agents.filter((a) => a.status !== 'lost');
  for (let i = 0; i < live.length; ++i) {
    for (let j = i + 1; j < live.length; ++j) {
      const A = live[i], B = live[j];
      const d = Math.hypot(A.x - B.x, A.y - B.y, A.z - B.z);
      const clearance = d - A.radius_m - B.radius_m;
      if (clearance < THRESHOLD_M) out.push({ a: A.id, b: B.id, distance_m: d, clearance_m: clearance });
    }
  }
  return out.sort((p, q) => p.clearance_m - q.clearance_m);
}

function hud(frame, close) {
  document.getElementById('title').textContent = `uavsim live: ${frame.scenario} (${frame.run})`;
  document.getElementById('clock').textContent = `step ${frame.step}, t = ${frame.time_s.toFixed(2)} s`;
  const counts = {};
  for (const a of frame.agents) counts[a.status] = (counts[a.status] ?? 0) + 1;
  document.getElementById('agents').textContent =
    `${frame.agents.length} UAVs: ` + Object.entries(counts).map(([k, v]) => `${v} ${k}`).join(', ');
  const el = document.getElementById('pairs');
  el.className = close.length ? 'warn' : '';
  el.textContent = close.length
    ? close.slice(0, 6).map((p) => `${frame.agents[p.a].name}–${frame.agents[p.b].name}: ` +
        `${p.clearance_m.toFixed(1)} m clearance`).join('\n') + (close.length > 6 ? ` … (${close.length})` : '')
    : `no pair closer than ${THRESHOLD_M} m clearance`;
  el.style.whiteSpace = 'pre';
}

function onFrame(frame) {
  const close = closePairs(frame);
  Object.assign(state, {
    run: frame.run, scenario: frame.scenario, step: frame.step, time_s: frame.time_s,
    agents: frame.agents.length, closePairs: close,
  });
  ++state.frames;
  view.update(frame, close);
  hud(frame, close);
}

// ---- foxglove.websocket.v1 ---------------------------------------------
function connect() {
  const ws = new WebSocket(`ws://${location.host}/`, 'foxglove.websocket.v1');
  ws.binaryType = 'arraybuffer';
  let frameSub = null;
  let sceneChannel = null;  // /scene/uavs: its last message holds the trails so far
  let trailSub = null;
  let backfilled = '';
  let nextSub = 1;
  const conn = document.getElementById('conn');
  ws.onopen = () => { state.connected = true; conn.textContent = `connected to ${location.host}`; };
  ws.onclose = () => {
    state.connected = false;
    conn.textContent = 'disconnected: retrying…';
    setTimeout(connect, 1000);
  };
  ws.onmessage = (ev) => {
    if (typeof ev.data === 'string') {
      const msg = JSON.parse(ev.data);
      if (msg.op === 'advertise') {
        const scene = msg.channels.find((c) => c.topic === '/scene/uavs');
        if (scene) sceneChannel = scene.id;
        const ch = msg.channels.find((c) => c.topic === '/uavsim/frame');
        if (ch) {
          frameSub = { id: nextSub++, channel: ch.id };
          ws.send(JSON.stringify({ op: 'subscribe', subscriptions: [{ id: frameSub.id, channelId: ch.id }] }));
        }
      } else if (msg.op === 'unadvertise' && frameSub && msg.channelIds.includes(frameSub.channel)) {
        frameSub = null;
      } else if (msg.op === 'status') {
        conn.textContent = `server: ${msg.message}`;
      }
      return;
    }
    const dv = new DataView(ev.data);
    if (dv.getUint8(0) !== 1) return;
    const sub = dv.getUint32(1, true);
    const json = () => JSON.parse(new TextDecoder().decode(new Uint8Array(ev.data, 13)));
    if (trailSub !== null && sub === trailSub) {
      // Joined mid-run: the trails flown so far, once, from the Foxglove scene.
      for (const e of json().entities) {
        const m = /^uav\/(\d+)$/.exec(e.id);
        if (m && e.lines && e.lines[0]) view.backfill(Number(m[1]), e.lines[0].points.map((p) => [p.x, p.y, p.z]));
      }
      ws.send(JSON.stringify({ op: 'unsubscribe', subscriptionIds: [trailSub] }));
      trailSub = null;
      return;
    }
    if (!frameSub || sub !== frameSub.id) return;
    const frame = json();
    onFrame(frame);
    if (backfilled !== frame.run && sceneChannel !== null && trailSub === null) {
      backfilled = frame.run;
      trailSub = nextSub++;
      ws.send(JSON.stringify({ op: 'subscribe', subscriptions: [{ id: trailSub, channelId: sceneChannel }] }));
    }
  };
}
connect();
