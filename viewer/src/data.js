// The replay data of the page: the JSON that `handy view` put in <script id="handy-replay-data">
// (src/io/replay.cc, docs/viewer.md), with its series decoded into typed arrays: first what the
// first frame needs, then the rest. Poses, E, E_d and t stay float64, so the page draws exactly
// the poses of timeseries.csv.
import { controllerKey, colorFor } from './colors.js';

function fromBase64(base64) {
  if (typeof Uint8Array.fromBase64 === 'function') return Uint8Array.fromBase64(base64); // native
  const text = atob(base64);
  const bytes = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) bytes[i] = text.charCodeAt(i);
  return bytes;
}

/**
 * Inflates zlib data with the browser's own DecompressionStream, written to directly (through a
 * Blob, the bytes would go to the browser process and back: two to three times slower).
 */
async function inflate(bytes) {
  const stream = new DecompressionStream('deflate');
  const writer = stream.writable.getWriter();
  // Not awaited (the readable side must be read for the write to end); bad data rejects the read.
  writer.write(bytes).catch(() => {});
  writer.close().catch(() => {});
  return new Uint8Array(await new Response(stream.readable).arrayBuffer());
}

/**
 * A series as src/io/replay.cc packs it (docs/viewer.md, "The data in the page"): base64 of
 * deflated, byte-shuffled, column-major values of m components; returned row-major (m per
 * sample) as a typed array of `Type`. One pass: byte b of value k * n + i (column k, sample i)
 * goes to byte b of value i * m + k.
 */
async function unpack(base64, Type, m) {
  const shuffled = await inflate(fromBase64(base64));
  const size = Type.BYTES_PER_ELEMENT;
  const count = shuffled.length / size;
  const columns = Math.max(m, 1);
  if (!Number.isInteger(count) || count % columns) throw new Error('a series of the wrong size');
  if (size === 1 && columns === 1) return new Type(shuffled.buffer);
  const n = count / columns;
  const stride = size * columns;
  const bytes = new Uint8Array(shuffled.length);
  for (let b = 0, j = 0; b < size; b++) {
    for (let k = 0; k < columns; k++) {
      for (let i = 0, to = k * size + b; i < n; i++, j++, to += stride) bytes[to] = shuffled[j];
    }
  }
  return new Type(bytes.buffer);
}

/** A list of numbers of the page data as a typed array (JSON writes NaN and infinities as null). */
function numbers(list, Type = Float64Array) {
  return Type.from(list, (v) => (v === null ? NaN : v));
}

/**
 * Reads the page's data for the first frame: the runs' metadata, each run's first sample (as
 * series of one sample), the box of its E and its largest thrust (replay.cc writes them in
 * `first`), and the reference paths (small). The other series are unpacked by loadSeries after
 * the first frame. Throws with a message when the data are missing or malformed.
 */
export async function loadReplay() {
  const element = document.getElementById('handy-replay-data');
  if (!element) throw new Error('this page has no replay data (write it with handy view)');
  const data = JSON.parse(element.textContent);
  performance.mark('handy:parsed');
  if (data.format !== 'handy-replay' || data.version !== 1)
    throw new Error(`unknown replay format ${data.format} version ${data.version}`);
  const keys = {};
  const references = await Promise.all(data.runs.map((run) => unpack(run.series.reference, Float64Array, 3)));
  data.runs.forEach((run, r) => {
    const f = run.first;
    if (!f) throw new Error(`run ${run.label}: no first sample (write the page again with this handy view)`);
    run.t = Float64Array.of(f.t);
    run.pose = numbers(f.pose);
    run.E = numbers(f.E);
    run.E_d = numbers(f.E_d);
    run.error = numbers(f.error, Float32Array);
    run.thrust = numbers(f.thrust, Float32Array);
    run.saturated = Uint8Array.from(f.saturated);
    run.E_min = numbers(f.E_min);
    run.E_max = numbers(f.E_max);
    run.thrustPeak = f.thrust_peak;
    run.reference = references[r];
    run.key = controllerKey(run.controller, run.solution, run.integral);
    run.color = colorFor(run.key);
    // Two runs of the same controller: the second and later get a dashed trail.
    run.duplicate = keys[run.key] || 0;
    keys[run.key] = run.duplicate + 1;
  });
  data.tEnd = Math.max(...data.runs.map((r) => r.t_end));
  data.tStart = Math.min(...data.runs.map((r) => r.t[0]));
  data.complete = false;
  return data;
}

/**
 * Unpacks every run's series (t, poses, E, E_d, errors, thrust, saturation) into the runs,
 * replacing the first-sample series of loadReplay; checks their lengths and that they start
 * with the first sample.
 */
export async function loadSeries(data) {
  await Promise.all(data.runs.map(async (run) => {
    const s = run.series;
    const n = run.samples;
    const k = run.vehicle.thrusters.length;
    const [t, pose, E, E_d, error, thrust, saturated] = await Promise.all([
      unpack(s.t, Float64Array, 1), unpack(s.pose, Float64Array, 6), unpack(s.E, Float64Array, 3),
      unpack(s.E_d, Float64Array, 3), unpack(s.error, Float32Array, 6),
      unpack(s.thrust, Float32Array, k), unpack(s.saturated, Uint8Array, k)]);
    const sizes = [t.length, pose.length / 6, E.length / 3, E_d.length / 3,
      error.length / 6, k ? thrust.length / k : n, k ? saturated.length / k : n];
    if (sizes.some((m) => m !== n)) throw new Error(`run ${run.label}: series of different lengths`);
    if (t[0] !== run.t[0] || t[n - 1] !== run.t_end || !pose.subarray(0, 6).every((v, c) => Object.is(v, run.pose[c])))
      throw new Error(`run ${run.label}: the series do not start with the first sample`);
    Object.assign(run, { t, pose, E, E_d, error, thrust, saturated });
    delete run.series;
  }));
  data.complete = true;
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
