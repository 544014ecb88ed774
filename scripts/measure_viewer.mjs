// Size and time to first draw of a replay page (handy view) in headless Chromium, the numbers
// docs/viewer.md reports. Not a test: timing depends on the machine.
//
//   node scripts/measure_viewer.mjs out/paper/replay.html [LOADS]     (default 5 loads)
//
// Prints the file size and, per load, the time from navigation to the first frame drawn
// (window.handyViewer.firstDrawMs) and the CPU time all of Chromium's processes used for it
// (from /proc: on a loaded machine the wall time grows, the CPU time much less), then medians.
import { createRequire } from 'node:module';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { resolve } from 'node:path';

/** [s] user + system CPU time of the process whose command line has `tag`, and its descendants. */
function cpuSeconds(tag) {
  const procs = [];
  for (const d of readdirSync('/proc')) {
    if (!/^[0-9]+$/.test(d)) continue;
    try {
      const stat = readFileSync(`/proc/${d}/stat`, 'utf8');
      const f = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
      procs.push({ pid: Number(d), ppid: Number(f[1]), ticks: Number(f[11]) + Number(f[12]),
        tagged: readFileSync(`/proc/${d}/cmdline`, 'utf8').includes(tag) });
    } catch { /* ended meanwhile */ }
  }
  const mine = new Set(procs.filter((p) => p.tagged).map((p) => p.pid));
  for (let grew = true; grew;) {
    grew = false;
    for (const p of procs) if (!mine.has(p.pid) && mine.has(p.ppid)) { mine.add(p.pid); grew = true; }
  }
  return procs.filter((p) => mine.has(p.pid)).reduce((s, p) => s + p.ticks, 0) / 100;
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
const times = [];
const cpu = [];
for (let k = 0; k < loads; k++) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.waitForTimeout(500);
  const before = cpuSeconds(tag);
  await page.goto(`file://${file}`);
  await page.waitForFunction(() => window.handyViewer !== undefined, null, { timeout: 120000 });
  cpu.push(cpuSeconds(tag) - before);
  times.push(await page.evaluate(() => window.handyViewer.firstDrawMs));
  await page.close();
}
await browser.close();
const median = (v) => [...v].sort((a, b) => a - b)[(v.length - 1) >> 1];
console.log(`${file}: ${(statSync(file).size / 1e6).toFixed(2)} MB`);
console.log(`first draw [ms]: ${times.map((t) => t.toFixed(0)).join(' ')}; median ${median(times).toFixed(0)}`);
console.log(`CPU to first draw [s]: ${cpu.map((t) => t.toFixed(2)).join(' ')}; median ${median(cpu).toFixed(2)}`);
console.log(`load average: ${readFileSync('/proc/loadavg', 'utf8').split(' ').slice(0, 3).join(' ')}`);
