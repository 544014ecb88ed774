// End-to-end tests of `handy view` in a real headless browser (docs/viewer.md, "Tests"):
// handy compare writes the paper study, handy view its replay, and Debian's Chromium (driven by
// playwright-core, no browser download) opens the page from file://. The page's drawn poses are
// read back and compared with timeseries.csv, screenshots are checked by pixel statistics.
//
// Environment (set by ctest, tests/viewer/CMakeLists.txt): HANDY_CLI (the handy program),
// HANDY_CHROMIUM (default /usr/bin/chromium), HANDY_TEST_OUT (where screenshots go).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { createRequire } from 'node:module';
import { mkdtempSync, mkdirSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { CHROMIUM_FLAGS } from './chromium_flags.mjs';

const require = createRequire(new URL('../../viewer/package.json', import.meta.url));
const { chromium } = require('playwright-core');

const SOURCE = resolve(new URL('../..', import.meta.url).pathname);
const HANDY = process.env.HANDY_CLI || join(SOURCE, 'build-test/handy');
const CHROMIUM = process.env.HANDY_CHROMIUM || '/usr/bin/chromium';
const OUT = process.env.HANDY_TEST_OUT || join(SOURCE, 'build-test/tests/viewer/output');

const T_TURN = 44.8; // [s] the first turn (H_p rolls into it, H_r crabs)
const TOLERANCE = 1e-9;

let work;
let browser;
const pages = {};

function handy(...args) {
  return execFileSync(HANDY, args, { cwd: SOURCE, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
}

/** timeseries.csv as columns of numbers (parseFloat reads the shortest round-trip text exactly). */
function readCsv(file) {
  const lines = readFileSync(file, 'utf8').trimEnd().split('\n');
  const names = lines[0].split(',');
  const rows = lines.slice(1).map((l) => l.split(',').map(Number));
  const col = Object.fromEntries(names.map((n, k) => [n, rows.map((r) => r[k])]));
  return { names, rows, col };
}

function rowAt(csv, t) {
  let best = 0;
  csv.col.t.forEach((v, i) => { if (Math.abs(v - t) < Math.abs(csv.col.t[best] - t)) best = i; });
  return best;
}

function assertPose(csv, i, pose, what) {
  assert.equal(pose.index, i, `${what}: sample index`);
  for (const k of ['x', 'y', 'z', 'phi', 'theta', 'psi']) {
    const logged = csv.col[k][i];
    assert.ok(Math.abs(pose[k] - logged) <= TOLERANCE,
      `${what}: ${k} drawn ${pose[k]}, timeseries.csv ${logged} (difference ${pose[k] - logged})`);
  }
}

/** Opens a replay page and records console errors, page errors and any network request. */
async function open(file) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('request', (r) => {
    if (!r.url().startsWith('file:') && !r.url().startsWith('data:') && !r.url().startsWith('blob:'))
      problems.push(`network request: ${r.url()}`);
  });
  await page.goto(`file://${file}`);
  await page.waitForFunction(() => window.handyViewer !== undefined, null, { timeout: 120000 });
  const error = await page.evaluate(() => window.handyViewer.error);
  assert.equal(error, undefined, `the page reports: ${error}`);
  return { page, problems };
}

/** Pixel statistics of a PNG, decoded by the browser: luminance spread, share of pixels unlike
 *  the most common colour, and (with `other`) the share of pixels that differ between the two. */
async function pixelStats(png, other) {
  const page = await browser.newPage();
  const stats = await page.evaluate(async ([a, b]) => {
    const load = async (b64) => {
      const img = new Image();
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width;
      c.height = img.height;
      const g = c.getContext('2d');
      g.drawImage(img, 0, 0);
      return g.getImageData(0, 0, img.width, img.height).data;
    };
    const pa = await load(a);
    const n = pa.length / 4;
    let sum = 0;
    let sum2 = 0;
    const counts = new Map();
    for (let i = 0; i < n; i++) {
      const y = 0.299 * pa[4 * i] + 0.587 * pa[4 * i + 1] + 0.114 * pa[4 * i + 2];
      sum += y;
      sum2 += y * y;
      const key = (pa[4 * i] << 16) | (pa[4 * i + 1] << 8) | pa[4 * i + 2];
      counts.set(key, (counts.get(key) || 0) + 1);
    }
    const mode = Math.max(...counts.values());
    const out = { std: Math.sqrt(sum2 / n - (sum / n) ** 2), notBackground: 1 - mode / n, colors: counts.size };
    if (b) {
      const pb = await load(b);
      let differ = 0;
      for (let i = 0; i < n; i++) {
        const d = Math.abs(pa[4 * i] - pb[4 * i]) + Math.abs(pa[4 * i + 1] - pb[4 * i + 1]) + Math.abs(pa[4 * i + 2] - pb[4 * i + 2]);
        if (d > 30) differ++;
      }
      out.differ = differ / n;
    }
    return out;
  }, [png.toString('base64'), other ? other.toString('base64') : null]);
  await page.close();
  return stats;
}

before(async () => {
  work = mkdtempSync(join(tmpdir(), 'handy-viewer-test-'));
  mkdirSync(OUT, { recursive: true });
  // The paper study (5 runs; no-H stops at 106.7 s) and its replay.
  handy('compare', 'studies/paper.yaml', '--out', join(work, 'paper'), '--no-plots', '--quiet');
  handy('view', join(work, 'paper'), '--out', join(work, 'paper.html'));
  // A study of one run, and a single run folder.
  writeFileSync(join(work, 'one.yaml'), [
    'name: one-run',
    `base: ${join(SOURCE, 'scenarios/paper-hp.yaml')}`,
    'set: {simulation.duration: 30}',
    'runs:',
    '  - label: H_r',
    '    set: {controller.solution: yaw}',
    '',
  ].join('\n'));
  handy('compare', join(work, 'one.yaml'), '--out', join(work, 'one'), '--no-plots', '--quiet');
  handy('view', join(work, 'one'), '--out', join(work, 'one.html'));
  handy('run', 'scenarios/paper-hr.yaml', '--out', join(work, 'run'), '--set', 'simulation.duration=12', '--quiet');
  handy('view', join(work, 'run'));
  browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: CHROMIUM_FLAGS });
  pages.paper = await open(join(work, 'paper.html'));
});

after(async () => {
  if (browser) await browser.close();
  if (work) rmSync(work, { recursive: true, force: true });
});

test('paper study: the page loads from file:// with no console errors and no network', async (t) => {
  const { page, problems } = pages.paper;
  const runs = await page.evaluate(() => window.handyViewer.runs());
  assert.deepEqual(runs, ['H_p', 'H_r', 'LOS', 'SMC', 'no-H']);
  const size = statSync(join(work, 'paper.html')).size;
  const firstDraw = await page.evaluate(() => window.handyViewer.firstDrawMs);
  // Reported, not asserted on time (docs/viewer.md gives the measured numbers).
  t.diagnostic(`paper replay: ${(size / 1e6).toFixed(1)} MB, first draw ${firstDraw.toFixed(0)} ms after navigation`);
  console.log(`viewer: paper replay ${(size / 1e6).toFixed(1)} MB, first draw ${firstDraw.toFixed(0)} ms`);
  assert.ok(size <= 25e6, `the paper replay is ${size} bytes, more than 25 MB`);
  assert.deepEqual(problems, []);
});

test('paper study: the first frame, drawn before the series are unpacked, is the first sample at the whole runs\' scale', async () => {
  const { page, problems } = pages.paper;
  const first = await page.evaluate(() => window.handyViewer.firstFrame);
  const peaks = [];
  for (const label of ['H_p', 'H_r', 'LOS', 'SMC', 'no-H']) {
    const csv = readCsv(join(work, 'paper', label, 'timeseries.csv'));
    assertPose(csv, 0, first.poses[label], `${label} in the first frame`);
    // The largest |thrust| of the run, as the page holds it (float32).
    let peak = 0;
    for (const name of csv.names.filter((n) => n.startsWith('F_'))) {
      for (const F of csv.col[name]) if (Number.isFinite(Math.fround(F))) peak = Math.max(peak, Math.abs(Math.fround(F)));
    }
    const metrics = JSON.parse(readFileSync(join(work, 'paper', label, 'metrics.json'), 'utf8'));
    peaks.push({ label, peak, failed: metrics.status === 'failed' });
  }
  // The arrows' scale: the largest peak of the runs that set a scale (a failed run whose peak is
  // more than 5 times the median peak diverged and does not: docs/viewer.md).
  const median = [...peaks.map((p) => p.peak)].sort((a, b) => a - b)[2];
  const scale = Math.max(...peaks.filter((p) => !(p.failed && p.peak > 5 * median)).map((p) => p.peak));
  assert.ok(scale > 0);
  assert.equal(first.forceMax, scale, `first frame: arrows scaled to ${first.forceMax} N, the runs give ${scale} N`);
  assert.equal(await page.evaluate(() => window.handyViewer.forceMax()), scale);
  // Until the series were in, the time controls waited and the bar said so; now they work.
  assert.equal(first.waiting, true);
  assert.deepEqual(await page.evaluate(() => [document.querySelector('.loading'), document.querySelector('.play').disabled,
    document.querySelector('.slider').disabled]), [null, false, false]);
  assert.deepEqual(problems, []);
});

test('paper study: the drawn poses at t = 44.8 s equal timeseries.csv to 1e-9', async () => {
  const { page, problems } = pages.paper;
  await page.evaluate((t) => window.handyViewer.seek(t), T_TURN);
  const rolls = {};
  for (const label of ['H_p', 'H_r', 'LOS', 'SMC', 'no-H']) {
    const csv = readCsv(join(work, 'paper', label, 'timeseries.csv'));
    const i = rowAt(csv, T_TURN);
    const pose = await page.evaluate((l) => window.handyViewer.drawnPose(l), label);
    assertPose(csv, i, pose, label);
    rolls[label] = Math.abs(pose.phi) * 180 / Math.PI;
  }
  // Fig. 7: H_p rolls into the turn, H_r stays upright.
  assert.ok(rolls.H_p > 8, `H_p roll ${rolls.H_p} deg`);
  assert.ok(rolls.H_r < 2, `H_r roll ${rolls.H_r} deg`);
  assert.deepEqual(problems, []);
});

test('paper study: top and rear views are drawn and differ between H_p and H_r', async () => {
  const { page, problems } = pages.paper;
  const shots = {};
  for (const view of ['top', 'rear']) {
    for (const label of ['H_p', 'H_r']) {
      await page.evaluate(([l, v, t]) => {
        const h = window.handyViewer;
        h.showOnly(l);
        h.follow(l);
        h.seek(t);
        h.setView(v);
      }, [label, view, T_TURN]);
      const png = await page.locator('.view3d canvas').screenshot();
      writeFileSync(join(OUT, `${view}-${label}.png`), png);
      const s = await pixelStats(png);
      assert.ok(s.std > 8 && s.notBackground > 0.02 && s.colors > 50,
        `${view} view of ${label} looks blank: ${JSON.stringify(s)}`);
      shots[`${view}-${label}`] = png;
    }
    const d = await pixelStats(shots[`${view}-H_p`], shots[`${view}-H_r`]);
    assert.ok(d.differ > 0.005, `${view} views of H_p and H_r do not differ: ${JSON.stringify(d)}`);
  }
  // The whole page, H_p and H_r from above in the turn as in Fig. 7, for the README
  // (docs/viewer-paper.png is this picture, reduced).
  await page.evaluate((t) => {
    const h = window.handyViewer;
    for (const l of h.runs()) h.setVisible(l, l === 'H_p' || l === 'H_r');
    h.follow('H_p');
    h.seek(t);
    h.setView('top');
  }, T_TURN);
  writeFileSync(join(OUT, 'paper-replay.png'), await page.screenshot());
  assert.deepEqual(problems, []);
});

test('paper study: NED the right way up; top view north up, east right; rear view looks ahead', async () => {
  const { page, problems } = pages.paper;
  const at = async (view) => page.evaluate(([v, t]) => {
    const h = window.handyViewer;
    h.follow('H_p');
    h.seek(t);
    h.setView(v);
    const p = h.drawnPose('H_p');
    return {
      p,
      here: h.project(p.x, p.y, p.z),
      deeper: h.project(p.x, p.y, p.z + 0.5),
      north: h.project(p.x + 0.5, p.y, p.z),
      east: h.project(p.x, p.y + 0.5, p.z),
      ahead: h.project(p.x + 3 * Math.cos(p.psi), p.y + 3 * Math.sin(p.psi), p.z),
      starboard: h.project(p.x - 0.5 * Math.sin(p.psi), p.y + 0.5 * Math.cos(p.psi), p.z),
    };
  }, [view, T_TURN]);
  for (const view of ['side', 'rear', 'path']) {
    const s = await at(view);
    assert.ok(s.deeper.y > s.here.y + 1, `${view} view: deeper is not lower on the screen: ${JSON.stringify(s)}`);
  }
  const top = await at('top');
  assert.ok(top.north.y < top.here.y - 5 && Math.abs(top.north.x - top.here.x) < 2, `top view: north is not up: ${JSON.stringify(top)}`);
  assert.ok(top.east.x > top.here.x + 5 && Math.abs(top.east.y - top.here.y) < 2, `top view: east is not right: ${JSON.stringify(top)}`);
  const rear = await at('rear');
  assert.ok(rear.starboard.x > rear.here.x + 5, `rear view: starboard is not right: ${JSON.stringify(rear)}`);
  assert.ok(Math.abs(rear.ahead.x - rear.here.x) < 3, `rear view: not looking along the heading: ${JSON.stringify(rear)}`);
  assert.deepEqual(problems, []);
});

test('paper study: play for 1 s advances the time', async (t) => {
  const { page, problems } = pages.paper;
  const wall0 = Date.now();
  const t0 = await page.evaluate(() => { const h = window.handyViewer; h.seek(10); h.setSpeed(1); h.play(); return h.time(); });
  await page.waitForTimeout(1000);
  // On a loaded machine a software-rendered frame can take long: wait for one if none came yet.
  await page.waitForFunction((s) => window.handyViewer.time() > s, t0, { timeout: 30000 });
  const [t1, playing, slider] = await page.evaluate(() => {
    const h = window.handyViewer;
    h.pause();
    return [h.time(), h.playing(), Number(document.querySelector('.slider').value)];
  });
  const wall = (Date.now() - wall0) / 1000;
  assert.equal(playing, false);
  // At 1x the replay advances by the wall-clock time between frames: never faster than the clock.
  assert.ok(t1 > t0 && t1 - t0 <= wall + 0.05, `played from ${t0} to ${t1} s in ${wall} s`);
  t.diagnostic(`played ${(t1 - t0).toFixed(3)} s of replay in ${wall.toFixed(3)} s`);
  assert.ok(Math.abs(slider - t1) < 1e-9, `the slider shows ${slider}, the time is ${t1}`);
  assert.deepEqual(problems, []);
});

test('paper study: runs that end at different times (no-H stops at 106.7 s)', async () => {
  const { page, problems } = pages.paper;
  const [end, endNoH] = await page.evaluate(() => [window.handyViewer.tEnd(), window.handyViewer.tEnd('no-H')]);
  assert.ok(Math.abs(end - 157.7) < 0.01, `the replay ends at ${end} s`);
  assert.ok(endNoH > 106 && endNoH < 107.5, `no-H ends at ${endNoH} s`);
  await page.evaluate(() => window.handyViewer.seek(130));
  const noH = readCsv(join(work, 'paper', 'no-H', 'timeseries.csv'));
  assertPose(noH, noH.rows.length - 1, await page.evaluate(() => window.handyViewer.drawnPose('no-H')), 'no-H at 130 s (its last sample)');
  const hp = readCsv(join(work, 'paper', 'H_p', 'timeseries.csv'));
  assertPose(hp, rowAt(hp, 130), await page.evaluate(() => window.handyViewer.drawnPose('H_p')), 'H_p at 130 s');
  // Play to the end: the time stops at the longest run's end.
  await page.evaluate(() => { const h = window.handyViewer; h.seek(157.5); h.setSpeed(20); h.play(); });
  await page.waitForFunction(() => !window.handyViewer.playing(), null, { timeout: 20000 });
  assert.equal(await page.evaluate(() => window.handyViewer.time()), end);
  assert.deepEqual(problems, []);
});

test('a study of one run and a run folder replay too', async () => {
  for (const [file, folder, label] of [[join(work, 'one.html'), join(work, 'one', 'H_r'), 'H_r'],
    [join(work, 'run', 'replay.html'), join(work, 'run'), 'run']]) {
    const { page, problems } = await open(file);
    assert.deepEqual(await page.evaluate(() => window.handyViewer.runs()), [label]);
    const csv = readCsv(join(folder, 'timeseries.csv'));
    for (const t of [0, 7.77, csv.col.t[csv.rows.length - 1]]) {
      await page.evaluate((s) => window.handyViewer.seek(s), t);
      assertPose(csv, rowAt(csv, t), await page.evaluate((l) => window.handyViewer.drawnPose(l), label), `${label} at ${t} s`);
    }
    const t0 = await page.evaluate(() => { const h = window.handyViewer; h.seek(1); h.setView('side'); h.play(); return h.time(); });
    await page.waitForFunction((s) => window.handyViewer.time() > s, t0, { timeout: 30000 });
    const t1 = await page.evaluate(() => { window.handyViewer.pause(); return window.handyViewer.time(); });
    assert.ok(t1 > t0, `played from ${t0} to ${t1} s`);
    const s = await pixelStats(await page.locator('.view3d canvas').screenshot());
    assert.ok(s.std > 8 && s.notBackground > 0.02, `side view looks blank: ${JSON.stringify(s)}`);
    assert.deepEqual(problems, []);
    await page.close();
  }
});
