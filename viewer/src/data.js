// The replay data of the page: the JSON that `handy view` put in <script id="handy-replay-data">
// (src/io/replay.cc, docs/viewer.md), with its series decoded into typed arrays. Poses, E, E_d
// and t stay float64, so the page draws exactly the poses of timeseries.csv.
import { controllerKey, colorFor } from './colors.js';

function decode(base64, Type) {
  let bytes;
  if (typeof Uint8Array.fromBase64 === 'function') {
    bytes = Uint8Array.fromBase64(base64); // native (Chromium 140+, Firefox 133+, Safari 18.2+)
  } else {
    const text = atob(base64);
    bytes = new Uint8Array(text.length);
    for (let i = 0; i < text.length; i++) bytes[i] = text.charCodeAt(i);
  }
  return new Type(bytes.buffer, bytes.byteOffset, bytes.byteLength / Type.BYTES_PER_ELEMENT);
}

/** Reads and decodes the page's data; throws with a message when it is missing or malformed. */
export function loadReplay() {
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
    run.t = decode(s.t, Float64Array);
    run.pose = decode(s.pose, Float64Array);
    run.E = decode(s.E, Float64Array);
    run.E_d = decode(s.E_d, Float64Array);
    run.reference = decode(s.reference, Float64Array);
    run.error = decode(s.error, Float32Array);
    run.thrust = decode(s.thrust, Float32Array);
    run.saturated = decode(s.saturated, Uint8Array);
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
