// Size and time to first draw of a replay page (handy view) in headless Chromium, the numbers
// docs/viewer.md reports. Not a test: timing depends on the machine.
//
//   node scripts/measure_viewer.mjs out/paper/replay.html [LOADS]     (default 5 loads)
//
// Per load, from the navigation's start:
// - first frame: the page's first WebGL draw call has been put on screen (two animation frames
//   after it: the frame that holds it has been produced). Seen from outside the page (a hook on
//   the WebGL context), so pages of older viewers are measured the same way;
// - ready: window.handyViewer is there (every series unpacked, the plots drawn);
// - the CPU time Chromium's processes used until then (from /proc, by process type: the page's
//   renderer, the GPU process that runs SwiftShader, the browser and the rest). On a loaded
//   machine the wall times grow with the load, the CPU times much less.
// Then the medians, and the load average. Each load is a fresh page in one browser (the first
// load also starts the GPU process: it is the cold one).
import { createRequire } from 'node:module';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { resolve } from 'node:path';

/** [s] user + system CPU time by process type of the process whose command line has `tag`, and
 *  of its descendants. */
function cpuSeconds(tag) {
  const procs = [];
  for (const d of readdirSync('/proc')) {
    if (!/^[0-9]+$/.test(d)) continue;
    try {
      const stat = readFileSync(`/proc/${d}/stat`, 'utf8');
      const f = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
      const cmdline = readFileSync(`/proc/${d}/cmdline`, 'utf8');
      const type = (/--type=([a-z-]+)/.exec(cmdline) || [null, 'browser'])[1];
      procs.push({ pid: Number(d), ppid: Number(f[1]), ticks: Number(f[11]) + Number(f[12]),
        tagged: cmdline.includes(tag), type });
    } catch { /* ended meanwhile */ }
  }
  const mine = new Set(procs.filter((p) => p.tagged).map((p) => p.pid));
  for (let grew = true; grew;) {
    grew = false;
    for (const p of procs) if (!mine.has(p.pid) && mine.has(p.ppid)) { mine.add(p.pid); grew = true; }
  }
  const out = { all: 0, renderer: 0, 'gpu-process': 0, browser: 0, other: 0 };
  for (const p of procs.filter((q) => mine.has(q.pid))) {
    const s = p.ticks / 100;
    out.all += s;
    out[p.type in out ? p.type : 'other'] += s;
  }
  return out;
}

const minus = (a, b) => Object.fromEntries(Object.keys(a).map((k) => [k, a[k] - b[k]]));

// In the page before its own scripts: the time two animation frames after the first WebGL draw.
function hookFirstFrame() {
  const get = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function getContext(kind, ...rest) {
    const gl = get.call(this, kind, ...rest);
    if (gl && /webgl/.test(kind) && !gl.handyHooked) {
      gl.handyHooked = true;
      for (const name of ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced']) {
        const draw = gl[name];
        if (!draw) continue;
        gl[name] = function hookedDraw(...args) {
          if (window.handyFirstDrawCall === undefined) {
            window.handyFirstDrawCall = performance.now();
            requestAnimationFrame(() => requestAnimationFrame(() => {
              window.handyFirstFrame = performance.now();
              console.debug('handy-measure: first frame'); // reaches the harness at once
            }));
          }
          return draw.apply(this, args);
        };
      }
    }
    return gl;
  };
}

const require = createRequire(new URL('../viewer/package.json', import.meta.url));
const { chromium } = require('playwright-core');
const { CHROMIUM_FLAGS } = await import('../tests/viewer/chromium_flags.mjs');

const file = resolve(process.argv[2] || 'out/paper/replay.html');
const loads = Number(process.argv[3] || 5);
const tag = `--handy-measure-${process.pid}`;
const browser = await chromium.launch({
  executablePath: process.env.HANDY_CHROMIUM || '/usr/bin/chromium', headless: true, args: [...CHROMIUM_FLAGS, tag],
});
const rows = [];
for (let k = 0; k < loads; k++) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.addInitScript(hookFirstFrame);
  await page.waitForTimeout(500);
  const load = readFileSync('/proc/loadavg', 'utf8').split(' ')[0];
  // The CPU times at the first frame are read when its console message arrives (the page goes
  // on unpacking meanwhile: polling the page would wait for it).
  let cpuFirst;
  const firstFrame = new Promise((resolve) => page.on('console', (m) => {
    if (m.text() === 'handy-measure: first frame' && !cpuFirst) { cpuFirst = minus(cpuSeconds(tag), before); resolve(); }
  }));
  const before = cpuSeconds(tag);
  await page.goto(`file://${file}`, { waitUntil: 'commit' });
  await firstFrame;
  await page.waitForFunction(() => window.handyViewer !== undefined, null, { timeout: 120000, polling: 50 });
  const cpuReady = minus(cpuSeconds(tag), before);
  const t = await page.evaluate(() => ({ first: window.handyFirstFrame, ready: performance.now(),
    error: window.handyViewer.error }));
  if (t.error) throw new Error(`the page reports: ${t.error}`);
  rows.push({ first: t.first / 1000, cpuFirst, ready: t.ready / 1000, cpuReady, load });
  await page.close();
}
await browser.close();
const median = (v) => [...v].sort((a, b) => a - b)[(v.length - 1) >> 1];
const list = (f) => `${rows.map((r) => f(r).toFixed(2)).join(' ')}; median ${median(rows.map(f)).toFixed(2)}`;
console.log(`${file}: ${(statSync(file).size / 1e6).toFixed(2)} MB, ${loads} loads (load average at each: ${rows.map((r) => r.load).join(' ')})`);
console.log(`first frame [s]:                 ${list((r) => r.first)}`);
console.log(`  CPU to it, all processes [s]:  ${list((r) => r.cpuFirst.all)}`);
console.log(`    renderer [s]:                ${list((r) => r.cpuFirst.renderer)}`);
console.log(`    GPU process [s]:             ${list((r) => r.cpuFirst['gpu-process'])}`);
console.log(`    browser and others [s]:      ${list((r) => r.cpuFirst.browser + r.cpuFirst.other)}`);
console.log(`ready [s]:                       ${list((r) => r.ready)}`);
console.log(`  CPU to it, all processes [s]:  ${list((r) => r.cpuReady.all)}`);
console.log(`load average: ${readFileSync('/proc/loadavg', 'utf8').split(' ').slice(0, 3).join(' ')}`);
