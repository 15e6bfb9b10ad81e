// tau4d report: reads the JSON embedded in the page (plans, tracks, train logs, evaluations) and
// draws an animated 3D view (three.js, ENU with z up) and the paper's figures (2D canvas plots).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const COLORS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#17becf', '#8c564b', '#e377c2', '#7f7f7f', '#bcbd22'];
const data = JSON.parse(document.getElementById('tau4d-data').textContent);
const byKind = (k) => data.inputs.filter((i) => i.kind === k);
const el = (tag, attrs = {}, text) => {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
};
const main = document.getElementById('main');
const section = (title) => {
  const s = el('section');
  s.appendChild(el('h2', {}, title));
  main.appendChild(s);
  return s;
};
const norm = (v) => Math.hypot(v[0], v[1], v[2]);
const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

// ---- 2D plots ----------------------------------------------------------------------------------
function plot(parent, { title, xlabel, ylabel, series, hline, band }) {
  const box = el('figure');
  const canvas = el('canvas', { width: 640, height: 300 });
  box.appendChild(canvas);
  box.appendChild(el('figcaption', {}, title));
  parent.appendChild(box);
  const ctx = canvas.getContext('2d');
  const W = canvas.width, H = canvas.height, L = 60, R = 110, T = 15, B = 40;
  let xmin = Infinity, xmax = -Infinity, ymin = Infinity, ymax = -Infinity;
  const all = series.concat(band ? [{ x: band.x, y: band.lo }, { x: band.x, y: band.hi }] : []);
  for (const s of all) {
    for (let i = 0; i < s.x.length; i++) {
      if (!Number.isFinite(s.y[i])) continue;
      xmin = Math.min(xmin, s.x[i]); xmax = Math.max(xmax, s.x[i]);
      ymin = Math.min(ymin, s.y[i]); ymax = Math.max(ymax, s.y[i]);
    }
  }
  if (hline !== undefined) { ymin = Math.min(ymin, hline.y); ymax = Math.max(ymax, hline.y); }
  if (!Number.isFinite(xmin)) return;
  if (ymax === ymin) { ymax += 1; ymin -= 1; }
  if (xmax === xmin) xmax += 1;
  const pad = 0.05 * (ymax - ymin); ymin -= pad; ymax += pad;
  const X = (x) => L + (x - xmin) / (xmax - xmin) * (W - L - R);
  const Y = (y) => H - B - (y - ymin) / (ymax - ymin) * (H - T - B);
  ctx.fillStyle = '#fff'; ctx.fillRect(0, 0, W, H);
  ctx.strokeStyle = '#999'; ctx.strokeRect(L, T, W - L - R, H - T - B);
  ctx.fillStyle = '#333'; ctx.font = '11px sans-serif';
  for (let k = 0; k <= 4; k++) {
    const xv = xmin + k / 4 * (xmax - xmin), yv = ymin + k / 4 * (ymax - ymin);
    ctx.fillText(xv.toPrecision(3), X(xv) - 12, H - B + 14);
    ctx.fillText(yv.toPrecision(3), 5, Y(yv) + 4);
  }
  ctx.fillText(xlabel, (L + W - R) / 2 - 20, H - 8);
  ctx.save(); ctx.translate(12, (T + H - B) / 2 + 30); ctx.rotate(-Math.PI / 2); ctx.fillText(ylabel, 0, 0); ctx.restore();
  if (band) {
    ctx.fillStyle = 'rgba(31,119,180,0.2)'; ctx.beginPath();
    band.x.forEach((x, i) => (i ? ctx.lineTo(X(x), Y(band.hi[i])) : ctx.moveTo(X(x), Y(band.hi[i]))));
    for (let i = band.x.length - 1; i >= 0; i--) ctx.lineTo(X(band.x[i]), Y(band.lo[i]));
    ctx.closePath(); ctx.fill();
  }
  if (hline !== undefined) {
    ctx.strokeStyle = '#000'; ctx.setLineDash([6, 4]); ctx.beginPath();
    ctx.moveTo(L, Y(hline.y)); ctx.lineTo(W - R, Y(hline.y)); ctx.stroke(); ctx.setLineDash([]);
    ctx.fillStyle = '#000'; ctx.fillText(hline.label, W - R + 4, Y(hline.y) + 4);
  }
  series.forEach((s, k) => {
    ctx.strokeStyle = s.color || COLORS[k % COLORS.length]; ctx.lineWidth = 1.5; ctx.beginPath();
    let pen = false;
    for (let i = 0; i < s.x.length; i++) {
      if (!Number.isFinite(s.y[i])) { pen = false; continue; }
      if (pen) ctx.lineTo(X(s.x[i]), Y(s.y[i])); else ctx.moveTo(X(s.x[i]), Y(s.y[i]));
      pen = true;
    }
    ctx.stroke();
    ctx.fillStyle = ctx.strokeStyle; ctx.fillText(s.label, W - R + 4, T + 12 + 13 * k);
  });
}

// ---- provenance ----------------------------------------------------------------------------------
{
  const s = section('Provenance');
  const p = data.provenance;
  const dl = el('dl');
  for (const [k, v] of Object.entries(p)) { dl.appendChild(el('dt', {}, k)); dl.appendChild(el('dd', {}, String(v))); }
  s.appendChild(dl);
  const ul = el('ul');
  for (const i of data.inputs) {
    const cfg = i.data.config ? ' — config ' + JSON.stringify(i.data.config) : '';
    const seed = i.data.seed !== undefined ? ' — seed ' + i.data.seed : '';
    ul.appendChild(el('li', {}, `${i.kind}: ${i.name}${seed}${cfg}`));
  }
  s.appendChild(ul);
}

// ---- 3D view ---------------------------------------------------------------------------------------
const api = { ready: false, time: 0, markers: [] };
window.__tau4d = api;
const scenes = byKind('plan').concat(byKind('track'));
if (scenes.length > 0) {
  const input = scenes[0];
  const d = input.data;
  const s = section(`3D view: ${input.name} (${input.kind}${d.planner ? ', ' + d.planner : ''})`);
  const view = el('div', { id: 'view' });
  s.appendChild(view);
  const controls = el('div', { class: 'timeline' });
  const play = el('button', { id: 'play' }, 'Play');
  const slider = el('input', { id: 'timeline', type: 'range', min: 0, max: 1000, value: 0 });
  const clock = el('span', { id: 'clock' }, '');
  controls.append(play, slider, clock);
  s.appendChild(controls);
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setSize(900, 520);
  renderer.setClearColor(0xf4f6f8);
  view.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.add(new THREE.AmbientLight(0xffffff, 0.6));
  const sun = new THREE.DirectionalLight(0xffffff, 0.8); sun.position.set(1, -1, 2); scene.add(sun);
  // Bounds of everything drawn.
  const box = new THREE.Box3();
  for (const u of d.uavs) for (const p of u.position) box.expandByPoint(new THREE.Vector3(...p));
  for (const o of d.obstacles || []) box.expandByPoint(new THREE.Vector3(...o.center));
  const size = box.getSize(new THREE.Vector3()).length() || 1;
  const centre = box.getCenter(new THREE.Vector3());
  const camera = new THREE.PerspectiveCamera(45, 900 / 520, size / 1000, size * 20);
  camera.up.set(0, 0, 1);  // ENU: z up
  camera.position.copy(centre).add(new THREE.Vector3(size * 0.8, -size * 1.1, size * 0.7));
  const orbit = new OrbitControls(camera, renderer.domElement);
  orbit.target.copy(centre); orbit.update();
  const grid = new THREE.GridHelper(size, 10, 0xcccccc, 0xe0e0e0); grid.rotation.x = Math.PI / 2;
  grid.position.set(centre.x, centre.y, box.min.z); scene.add(grid);
  scene.add(new THREE.AxesHelper(size / 10));
  for (const o of d.obstacles || []) {
    const m = new THREE.Mesh(new THREE.SphereGeometry(o.radius, 32, 16), new THREE.MeshLambertMaterial({ color: 0x888888 }));
    m.position.set(...o.center); scene.add(m);
  }
  const rSafe = d.r_safe || 1;
  d.uavs.forEach((u, k) => {
    const color = new THREE.Color(COLORS[k % COLORS.length]);
    const line = new THREE.BufferGeometry().setFromPoints(u.position.map((p) => new THREE.Vector3(...p)));
    scene.add(new THREE.Line(line, new THREE.LineBasicMaterial({ color })));
    if (u.planned_position) {
      const g = new THREE.BufferGeometry().setFromPoints(u.planned_position.map((p) => new THREE.Vector3(...p)));
      const dashed = new THREE.Line(g, new THREE.LineDashedMaterial({ color, dashSize: size / 80, gapSize: size / 120 }));
      dashed.computeLineDistances(); scene.add(dashed);
    }
    const marker = new THREE.Mesh(new THREE.SphereGeometry(Math.max(rSafe * 0.25, size / 300), 16, 8), new THREE.MeshLambertMaterial({ color }));
    const shell = new THREE.Mesh(new THREE.SphereGeometry(rSafe, 24, 12),
      new THREE.MeshLambertMaterial({ color, transparent: true, opacity: 0.18, depthWrite: false }));
    scene.add(marker); scene.add(shell);
    api.markers.push({ u, marker, shell });
  });
  let t0 = Infinity, t1 = -Infinity;
  for (const u of d.uavs) { t0 = Math.min(t0, u.t[0]); t1 = Math.max(t1, u.t[u.t.length - 1]); }
  const positionAt = (u, t) => {
    const ts = u.t;
    if (t <= ts[0]) return u.position[0];
    if (t >= ts[ts.length - 1]) return u.position[ts.length - 1];
    let lo = 0, hi = ts.length - 1;
    while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (ts[mid] <= t) lo = mid; else hi = mid; }
    const f = (t - ts[lo]) / (ts[hi] - ts[lo]);
    return u.position[lo].map((x, i) => x + f * (u.position[hi][i] - x));
  };
  const render = () => renderer.render(scene, camera);
  api.setTime = (t) => {
    api.time = Math.min(Math.max(t, t0), t1);
    for (const m of api.markers) {
      const p = positionAt(m.u, api.time);
      m.marker.position.set(...p); m.shell.position.set(...p);
      m.marker.visible = m.shell.visible = api.time >= m.u.t[0] && api.time <= m.u.t[m.u.t.length - 1] + 1e-9;
    }
    slider.value = String(Math.round((api.time - t0) / (t1 - t0 || 1) * 1000));
    clock.textContent = `t = ${api.time.toFixed(2)} s`;
    render();
  };
  api.uavPositions = () => api.markers.map((m) => m.marker.position.toArray());
  api.timeRange = [t0, t1];
  slider.addEventListener('input', () => api.setTime(t0 + Number(slider.value) / 1000 * (t1 - t0)));
  let playing = false, last = 0;
  const speed = (t1 - t0) / 20;  // the whole flight in 20 s
  play.addEventListener('click', () => { playing = !playing; play.textContent = playing ? 'Pause' : 'Play'; last = performance.now(); });
  orbit.addEventListener('change', render);
  const loop = (now) => {
    if (playing) {
      api.setTime(api.time + (now - last) / 1000 * speed);
      if (api.time >= t1) { playing = false; play.textContent = 'Play'; }
    }
    last = now;
    requestAnimationFrame(loop);
  };
  requestAnimationFrame(loop);
  api.setTime(t0);
}

// ---- figures -----------------------------------------------------------------------------------------
for (const input of byKind('trainlog')) {
  const d = input.data;
  const s = section(`Training cost per episode (Fig. 6): ${input.name}`);
  const x = d.episodes.map((_, i) => i + 1), y = d.episodes.map((e) => e.cost_mean);
  const w = 20, mean = [], lo = [], hi = [];
  for (let i = 0; i < y.length; i++) {
    const part = y.slice(Math.max(0, i - w + 1), i + 1);
    const m = part.reduce((a, b) => a + b, 0) / part.length;
    const sd = Math.sqrt(part.reduce((a, b) => a + (b - m) * (b - m), 0) / part.length);
    mean.push(m); lo.push(m - sd); hi.push(m + sd);
  }
  plot(s, { title: `Mean Eq. 13 cost per UAV of every episode, cases one after another; band: mean ± std over 20 episodes. Converged (std/mean < 0.1 on the last case): ${d.converged}`,
    xlabel: 'episode', ylabel: 'cost', series: [{ x, y, label: 'episode', color: '#aaaaaa' }, { x, y: mean, label: 'mean of 20' }], band: { x, lo, hi } });
}

function planFigures(input) {
  const d = input.data;
  const s = section(`${input.kind === 'track' ? 'Flown' : 'Planned'} trajectories: ${input.name}`);
  const rSafe = d.r_safe || 1;
  const uavs = d.uavs;
  // Figs. 9–10: closest distance to the other UAVs and to the obstacles.
  const sep = uavs.map((u) => ({ x: u.t, y: u.t.map((t, k) => {
    let best = Infinity;
    for (const v of uavs) {
      if (v === u) continue;
      const j = v.t.indexOf(t);
      if (j >= 0) best = Math.min(best, dist(u.position[k], v.position[j]));
    }
    return best;
  }), label: u.id }));
  if (uavs.length > 1) plot(s, { title: 'Closest distance of each UAV to another UAV (Fig. 9)', xlabel: 't [s]', ylabel: 'distance [m]', series: sep, hline: { y: rSafe, label: 'R_safe' } });
  if ((d.obstacles || []).length > 0) {
    const clr = uavs.map((u) => ({ x: u.t, y: u.position.map((p) => Math.min(...d.obstacles.map((o) => dist(p, o.center) - o.radius))), label: u.id }));
    plot(s, { title: 'Distance of each UAV to the nearest obstacle surface (Fig. 10)', xlabel: 't [s]', ylabel: 'clearance [m]', series: clr, hline: { y: rSafe, label: 'R_safe' } });
  }
  // Figs. 11–12: positions of one UAV and the speeds of all.
  const u0 = uavs[Math.min(3, uavs.length - 1)];
  plot(s, { title: `Position of ${u0.id} (Fig. 11)`, xlabel: 't [s]', ylabel: 'position [m]',
    series: ['x', 'y', 'z'].map((n, i) => ({ x: u0.t, y: u0.position.map((p) => p[i]), label: n })) });
  plot(s, { title: 'Speed of every UAV (Fig. 12)', xlabel: 't [s]', ylabel: 'speed [m/s]', series: uavs.map((u) => ({ x: u.t, y: u.velocity.map(norm), label: u.id })) });
  if (input.kind === 'track') {
    plot(s, { title: 'Planned against flown: position error', xlabel: 't [s]', ylabel: 'error [m]',
      series: uavs.map((u) => ({ x: u.t, y: u.position.map((p, k) => dist(p, u.planned_position[k])), label: u.id })) });
  }
  // Figs. 14–18 (formation flights): positions and velocities relative to the second UAV.
  if (uavs.length >= 3) {
    const ref = uavs[1];
    const others = uavs.filter((u) => u !== ref);
    const rel = (f) => others.map((u) => ({ x: u.t, y: u.t.map((t, k) => { const j = ref.t.indexOf(t); return j < 0 ? NaN : f(u, k, j); }), label: `${u.id} − ${ref.id}` }));
    plot(s, { title: `Distance from ${ref.id} (Figs. 14–15)`, xlabel: 't [s]', ylabel: 'distance [m]', series: rel((u, k, j) => dist(u.position[k], ref.position[j])) });
    plot(s, { title: `Velocity difference to ${ref.id} (Figs. 16–18)`, xlabel: 't [s]', ylabel: '‖Δv‖ [m/s]', series: rel((u, k, j) => dist(u.velocity[k], ref.velocity[j])) });
  }
}
for (const input of byKind('plan').concat(byKind('track'))) planFigures(input);

// ---- Tables 1 and 2 ------------------------------------------------------------------------------
const PAPER = {
  maql: { t: [0.0729, 0.0715, 0.0713, 0.0677, 0.0780], ratio: 1.646, conflicts: [2, 1, 1] },
  drho: { t: [0.247, 0.319, 0.403, 0.407, 0.695], ratio: 1, conflicts: [0, 0, 0] },
};
for (const input of byKind('eval')) {
  const d = input.data;
  const s = section(`Tables 1 and 2: ${input.name} (${d.cases} cases)`);
  const t1 = el('table', { class: 'table1' });
  t1.appendChild(el('caption', {}, 'Table 1. Mean decision time t̄ (s) by communication-established UAVs, and C̄_r'));
  const head = el('tr'); ['', '1', '2', '3', '4', '5', 'C̄_r', 'cost/UAV'].forEach((h) => head.appendChild(el('th', {}, h))); t1.appendChild(head);
  const row = (label, cells) => { const r = el('tr'); r.appendChild(el('th', {}, label)); cells.forEach((c) => r.appendChild(el('td', {}, c))); t1.appendChild(r); };
  for (const [name, p] of Object.entries(d.planners)) {
    const times = [1, 2, 3, 4, 5].map((g) => (p.decision_time_by_group_size_s[g] !== undefined ? p.decision_time_by_group_size_s[g].toExponential(2) : '—'));
    const ratio = name === 'maql' && d.cost_ratio ? d.cost_ratio.toFixed(3) : name === 'drho' ? '1' : '';
    row(`${name} (tau4d)`, times.concat([ratio, p.cost_mean.toFixed(3)]));
  }
  row('tau-MAQL (paper)', PAPER.maql.t.map(String).concat([String(PAPER.maql.ratio), '']));
  row('I-tau-GDRHO (paper)', PAPER.drho.t.map(String).concat(['1', '']));
  s.appendChild(t1);
  const t2 = el('table', { class: 'table2' });
  t2.appendChild(el('caption', {}, `Table 2. Cases (of ${d.cases}; paper: of 95) with conflicts: UAVs only, obstacles only, both`));
  const h2 = el('tr'); ['', 'N_cu', 'N_co', 'N_cb', 'over v_max'].forEach((h) => h2.appendChild(el('th', {}, h))); t2.appendChild(h2);
  const row2 = (label, cells) => { const r = el('tr'); r.appendChild(el('th', {}, label)); cells.forEach((c) => r.appendChild(el('td', {}, String(c)))); t2.appendChild(r); };
  for (const [name, p] of Object.entries(d.planners)) {
    row2(`${name} (tau4d)`, [p.cases_conflict_uav_only, p.cases_conflict_obstacle_only, p.cases_conflict_both, p.cases_speed_limit_exceeded]);
  }
  row2('tau-MAQL (paper)', PAPER.maql.conflicts.concat(['']));
  row2('I-tau-GDRHO (paper)', PAPER.drho.conflicts.concat(['']));
  s.appendChild(t2);
}
api.ready = true;
