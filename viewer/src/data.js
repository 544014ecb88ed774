// The replay data of the page: the JSON that `handy view` put in <script id="handy-replay-data">
// (src/io/replay.cc, docs/viewer.md), with its series decoded into typed arrays. Poses, E, E_d
// and t stay float64, so the page draws exactly the poses of timeseries.csv.
import { controllerKey, colorFor } from './colors.js';

function fromBase64(base64) {
  if (typeof Uint8Array.fromBase64 === 'function') return Uint8Array.fromBase64(base64); // native
  const text = atob(base64);
  const bytes = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) bytes[i] = text.charCodeAt(i);
  return bytes;
}

/** Inflates zlib data with the browser's own DecompressionStream. */
async function inflate(bytes) {
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('deflate'));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

/**
 * A series as src/io/replay.cc packs it (docs/viewer.md, "The data in the page"): base64 of
 * deflated, byte-shuffled, column-major values of m components; returned row-major (m per
 * sample) as a typed array of `Type`.
 */
async function unpack(base64, Type, m) {
  const shuffled = await inflate(fromBase64(base64));
  const size = Type.BYTES_PER_ELEMENT;
  const count = shuffled.length / size;
  const bytes = new Uint8Array(shuffled.length);
  for (let b = 0; b < size; b++) {
    const plane = b * count;
    for (let i = 0; i < count; i++) bytes[i * size + b] = shuffled[plane + i];
  }
  const columns = new Type(bytes.buffer);
  if (m <= 1) return columns;
  const n = count / m;
  const rows = new Type(count);
  for (let k = 0; k < m; k++) for (let i = 0; i < n; i++) rows[i * m + k] = columns[k * n + i];
  return rows;
}

/** Reads and decodes the page's data; throws with a message when it is missing or malformed. */
export async function loadReplay() {
  const element = document.getElementById('handy-replay-data');
  if (!element) throw new Error('this page has no replay data (write it with handy view)');
  const data = JSON.parse(element.textContent);
  if (data.format !== 'handy-replay' || data.version !== 1)
    throw new Error(`unknown replay format ${data.format} version ${data.version}`);
  const keys = {};
  for (const run of data.runs) {
    const s = run.series;
    const n = run.samples;
    const k = run.vehicle.thrusters.length;
    [run.t, run.pose, run.E, run.E_d, run.reference, run.error, run.thrust, run.saturated] = await Promise.all([
      unpack(s.t, Float64Array, 1), unpack(s.pose, Float64Array, 6), unpack(s.E, Float64Array, 3),
      unpack(s.E_d, Float64Array, 3), unpack(s.reference, Float64Array, 3), unpack(s.error, Float32Array, 6),
      unpack(s.thrust, Float32Array, k), unpack(s.saturated, Uint8Array, k)]);
    delete run.series;
    const sizes = [run.t.length, run.pose.length / 6, run.E.length / 3, run.E_d.length / 3,
      run.error.length / 6, k ? run.thrust.length / k : n, k ? run.saturated.length / k : n];
    if (sizes.some((m) => m !== n)) throw new Error(`run ${run.label}: series of different lengths`);
    run.key = controllerKey(run.controller, run.solution, run.integral);
    run.color = colorFor(run.key);
    // Two runs of the same controller: the second and later get a dashed trail.
    run.duplicate = keys[run.key] || 0;
    keys[run.key] = run.duplicate + 1;
  }
  data.tEnd = Math.max(...data.runs.map((r) => r.t[r.t.length - 1]));
  data.tStart = Math.min(...data.runs.map((r) => r.t[0]));
  return data;
}

/** The index of the last sample at or before time t (the first sample before the start). */
export function sampleAt(run, t) {
  const ts = run.t;
  if (!(t > ts[0])) return 0;
  let lo = 0;
  let hi = ts.length - 1;
  // Half a microsecond of slack, so that t = 44.8 finds the sample logged as 44.800000000000004.
  const target = t + 5e-7;
  if (target >= ts[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (ts[mid] <= target) lo = mid;
    else hi = mid;
  }
  return lo;
}

/**
 * The runs that set a scale: all but the failed runs whose peak is more than 5 times the median
 * peak of the runs (they diverged), as the figures do (docs/figures.md). `peak(run)` is finite.
 */
export function scaleSetters(runs, peak) {
  const peaks = runs.map(peak);
  const sorted = [...peaks].sort((a, b) => a - b);
  const median = sorted[(sorted.length - 1) >> 1];
  return runs.filter((r, i) => !(r.status === 'failed' && peaks[i] > 5 * median));
}
