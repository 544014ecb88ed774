// Size and time to first draw of a replay page (handy view) in headless Chromium, the numbers
// docs/viewer.md reports. Not a test: timing depends on the machine.
//
//   node scripts/measure_viewer.mjs out/paper/replay.html [LOADS]     (default 5 loads)
//
// Prints the file size and, per load, the time from navigation to the first frame drawn
// (window.handyViewer.firstDrawMs), then the median.
import { createRequire } from 'node:module';
import { statSync } from 'node:fs';
import { resolve } from 'node:path';

const require = createRequire(new URL('../viewer/package.json', import.meta.url));
const { chromium } = require('playwright-core');
const { CHROMIUM_FLAGS } = await import('../tests/viewer/chromium_flags.mjs');

const file = resolve(process.argv[2] || 'out/paper/replay.html');
const loads = Number(process.argv[3] || 5);
const browser = await chromium.launch({
  executablePath: process.env.HANDY_CHROMIUM || '/usr/bin/chromium', headless: true, args: CHROMIUM_FLAGS,
});
const times = [];
for (let k = 0; k < loads; k++) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.goto(`file://${file}`);
  await page.waitForFunction(() => window.handyViewer !== undefined, null, { timeout: 120000 });
  times.push(await page.evaluate(() => window.handyViewer.firstDrawMs));
  await page.close();
}
await browser.close();
times.sort((a, b) => a - b);
console.log(`${file}: ${(statSync(file).size / 1e6).toFixed(2)} MB`);
console.log(`first draw [ms]: ${times.map((t) => t.toFixed(0)).join(' ')}; median ${times[(times.length - 1) >> 1].toFixed(0)}`);
