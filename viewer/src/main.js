// handy view's page: reads the replay data in the page, builds the scene, the controls and the
// time plots, and runs the playback (docs/viewer.md). window.handyViewer is the page's API for
// tests and scripts (seek, play, views, the drawn poses).
import './ui.css';
import { loadReplay, loadSeries, sampleAt } from './data.js';
import { ReplayScene } from './scene.js';
import { TimePlots } from './plots.js';

const SPEEDS = [0.25, 0.5, 1, 2, 5, 10, 20];
const VIEWS = [
  ['path', 'whole path'],
  ['top', 'top'],
  ['side', 'side'],
  ['rear', 'rear'],
];
const DEG = 180 / Math.PI;

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}

function fmt(v, digits) {
  return Number.isFinite(v) ? v.toFixed(digits) : String(v);
}

async function start() {
  // Once the document is parsed (this script is its last element), not inside the parser's
  // script step: run from there to the first frame, the WebGL set-up took about a second longer.
  if (document.readyState === 'loading') {
    await new Promise((resolve) => document.addEventListener('DOMContentLoaded', resolve, { once: true }));
  }
  const t0 = performance.now();
  performance.mark('handy:start');
  const data = await loadReplay();
  performance.mark('handy:first-data');
  document.title = `handy replay: ${data.title}`;
  const app = document.getElementById('app');
  const view3d = el('div', { class: 'view3d' });
  const side = el('div', { class: 'side' });
  const bar = el('div', { class: 'bar' });
  app.append(el('div', { class: 'main' }, view3d, side), bar);

  const state = { t: data.tStart, playing: false, speed: 1, last: 0 };

  // --- controls ---
  const play = el('button', { class: 'play', title: 'play / pause (space)' }, 'play');
  const back = el('button', { title: 'one sample back (left arrow)' }, '\u25c0|');
  const fwd = el('button', { title: 'one sample on (right arrow)' }, '|\u25b6');
  const speed = el('select', { title: 'replay speed' });
  for (const s of SPEEDS) speed.append(el('option', { value: String(s) }, `${s}x`));
  speed.value = '1';
  const slider = el('input', { type: 'range', min: String(data.tStart), max: String(data.tEnd), step: 'any', value: String(data.tStart), class: 'slider' });
  const clock = el('span', { class: 'clock' });
  // In the bar from the first frame on (no layout shift): shown while the series are unpacked.
  const loading = el('span', { class: 'loading' },
    `unpacking ${data.runs.reduce((n, r) => n + r.samples, 0)} samples\u2026`);
  const views = el('span', { class: 'views' });
  const viewButtons = {};
  for (const [name, text] of VIEWS) {
    viewButtons[name] = el('button', { onclick: () => setView(name) }, text);
    views.append(viewButtons[name]);
  }
  const followBox = el('input', { type: 'checkbox', id: 'follow' });
  const followRun = el('select', { title: 'the run the views and the readout follow' });
  data.runs.forEach((r, i) => followRun.append(el('option', { value: String(i) }, r.label)));
  bar.append(play, back, fwd, speed, slider, clock, loading, views,
    el('label', { for: 'follow' }, followBox, ' follow'), followRun);
  // Time moves once the series are in: until then these wait (and `loading` says why).
  const timeControls = [play, back, fwd, slider];
  for (const c of timeControls) c.disabled = true;

  // The scene once the bar is full: its canvas gets the size it keeps (scene.js).
  const scene = new ReplayScene(view3d, data);
  performance.mark('handy:scene');

  // --- legend and readout ---
  const legend = el('div', { class: 'legend' });
  const title = el('div', { class: 'title' }, data.title);
  const description = el('div', { class: 'description' }, data.description || '');
  const boxes = data.runs.map((run, i) => {
    const box = el('input', { type: 'checkbox' });
    box.checked = true;
    box.addEventListener('change', () => setVisible(i, box.checked));
    const status = run.status === 'failed'
      ? ` stopped at ${fmt(run.t_end, 2)} s${run.message ? `: ${run.message}` : ''}` : '';
    legend.append(el('label', { class: 'run' }, box, el('span', { class: 'swatch', style: `background:${run.color}` }),
      ` ${run.label} `, el('span', { class: 'detail' }, `${run.controller}${run.solution ? ` ${run.solution}` : ''}${status}`)));
    return box;
  });
  const readout = el('pre', { class: 'readout' });
  const key = el('div', { class: 'key' },
    `body axes x (red) forward, y (green) starboard, z (blue) down; E: sphere, E_d: black; thrust: arrows, `
    + `0.5 m = ${fmt(scene.forceMax, 1)} N, red at a limit; reference: dashed.`
    + (data.runs.some((r) => r.current.speed > 0) ? ' Current: blue arrows.' : ''));
  const plotBox = el('div', { class: 'plots' });
  side.append(title, description, legend, readout, key, plotBox);
  // The plots are built after the scene's first frame (below), so that the scene shows at once.
  let plots = { setTime() {}, setVisible() {}, resize() {} };

  function updateReadout() {
    const a = scene.followed;
    const r = a.run;
    const i = a.index;
    const p = r.pose;
    readout.textContent = `${r.label} at t = ${fmt(r.t[i], 2)} s (sample ${i} of ${r.samples - 1})\n`
      + `x, y, z      ${fmt(p[6 * i], 3)}  ${fmt(p[6 * i + 1], 3)}  ${fmt(p[6 * i + 2], 3)} m\n`
      + `roll, pitch, yaw ${fmt(p[6 * i + 3] * DEG, 2)}  ${fmt(p[6 * i + 4] * DEG, 2)}  ${fmt(p[6 * i + 5] * DEG, 2)} deg\n`
      + `error of E   ${fmt(r.error[6 * i] * 1e3, 2)}  ${fmt(r.error[6 * i + 1] * 1e3, 2)}  ${fmt(r.error[6 * i + 2] * 1e3, 2)} mm`;
  }

  function showTime(t) {
    state.t = Math.min(Math.max(t, data.tStart), data.tEnd);
    scene.showTime(state.t);
    slider.value = String(state.t);
    clock.textContent = `${fmt(state.t, 2)} / ${fmt(data.tEnd, 2)} s`;
    plots.setTime(state.t);
    updateReadout();
  }
  function seek(t) {
    showTime(t);
    scene.render();
    return state.t;
  }
  function setPlaying(on) {
    if (on && state.t >= data.tEnd) showTime(data.tStart);
    state.playing = on;
    state.last = performance.now();
    play.textContent = on ? 'pause' : 'play';
  }
  function stepSample(direction) {
    setPlaying(false);
    const r = scene.followed.run;
    const i = Math.min(Math.max(sampleAt(r, state.t) + direction, 0), r.t.length - 1);
    seek(r.t[i]);
  }
  function setView(name) {
    scene.setView(name);
    for (const [n, b] of Object.entries(viewButtons)) b.classList.toggle('active', n === name);
    scene.render();
  }
  function setVisible(i, on) {
    boxes[i].checked = on;
    scene.actors[i].root.visible = on;
    plots.setVisible(i, on);
    scene.dirty = true;
  }
  function follow(i) {
    followRun.value = String(i);
    scene.follow_(scene.actors[i]);
    updateReadout();
  }

  play.addEventListener('click', () => setPlaying(!state.playing));
  back.addEventListener('click', () => stepSample(-1));
  fwd.addEventListener('click', () => stepSample(+1));
  speed.addEventListener('change', () => { state.speed = Number(speed.value); });
  slider.addEventListener('input', () => { setPlaying(false); showTime(Number(slider.value)); });
  followBox.addEventListener('change', () => { scene.follow = followBox.checked; });
  followRun.addEventListener('change', () => follow(Number(followRun.value)));
  window.addEventListener('keydown', (e) => {
    if (e.target instanceof HTMLInputElement && e.target.type !== 'range') return;
    if (!data.complete) return; // the series are being unpacked
    if (e.key === ' ') { setPlaying(!state.playing); e.preventDefault(); }
    if (e.key === 'ArrowLeft') { stepSample(-1); e.preventDefault(); }
    if (e.key === 'ArrowRight') { stepSample(+1); e.preventDefault(); }
  });
  new ResizeObserver(() => plots.resize()).observe(plotBox);

  // --- playback: replay time advances by the wall-clock time between frames times the speed ---
  function frame(now) {
    if (state.playing) {
      const t = state.t + (Math.max(0, now - state.last) / 1000) * state.speed;
      state.last = now;
      showTime(t);
      if (state.t >= data.tEnd) setPlaying(false);
    }
    if (scene.dirty) scene.render();
    requestAnimationFrame(frame);
  }

  // The first frame: every run at its first sample (data.js loadReplay). Then the whole series
  // are unpacked, and the plots built, while it shows.
  showTime(data.tStart);
  setView('path');
  performance.mark('handy:first-render');
  // Two animation frames later the frame that holds the first render has been produced.
  await new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
  const firstDrawMs = performance.now();
  performance.mark('handy:first-frame');
  // What the first frame drew (the tests compare it with the whole series).
  const firstFrame = {
    poses: Object.fromEntries(scene.actors.map((a) => [a.run.label, scene.drawnPose(a)])),
    forceMax: scene.forceMax,
    waiting: timeControls.every((c) => c.disabled) && loading.isConnected,
  };
  await loadSeries(data);
  loading.remove();
  for (const c of timeControls) c.disabled = false;
  performance.mark('handy:series');
  scene.seriesLoaded();
  showTime(state.t);
  scene.render();
  plots = new TimePlots(plotBox, data, (t) => seek(t));
  data.runs.forEach((r, i) => plots.setVisible(i, boxes[i].checked));
  plots.setTime(state.t);
  performance.mark('handy:ready');

  window.handyViewer = {
    ready: true,
    /** [ms] from navigation start to the first frame on screen (every run at its first
     *  sample), and from the script's start to it. */
    firstDrawMs,
    buildMs: firstDrawMs - t0,
    /** [ms] from navigation start to everything (series, plots) in place. */
    readyMs: performance.now(),
    /** The first frame, drawn before the series were unpacked: each run's drawn pose, the
     *  force [N] that the thrust arrows draw 0.5 m long, and whether the time controls waited. */
    firstFrame,
    forceMax: () => scene.forceMax,
    runs: () => data.runs.map((r) => r.label),
    tEnd: (label) => (label === undefined ? data.tEnd : data.runs.find((r) => r.label === label).t_end),
    time: () => state.t,
    seek,
    play: () => setPlaying(true),
    pause: () => setPlaying(false),
    playing: () => state.playing,
    setSpeed: (s) => { state.speed = s; speed.value = String(s); },
    setView,
    follow: (label) => follow(data.runs.findIndex((r) => r.label === label)),
    setVisible: (label, on) => setVisible(data.runs.findIndex((r) => r.label === label), on),
    showOnly: (label) => data.runs.forEach((r, i) => setVisible(i, r.label === label)),
    /** The pose the scene draws for a run now: x, y, z [m], phi, theta, psi [rad] (NED). */
    drawnPose: (label) => scene.drawnPose(scene.actors[data.runs.findIndex((r) => r.label === label)]),
    /** Where the NED point (x, y, z) [m] is drawn on the canvas [px from its top left]. */
    project: (x, y, z) => scene.project(x, y, z),
    render: () => scene.render(),
  };
  requestAnimationFrame(frame);
}

start().catch((e) => {
  console.error(`handy replay: ${e.message}`);
  document.getElementById('app').textContent = `handy replay: ${e.message}`;
  window.handyViewer = { ready: false, error: String(e.message) };
});
