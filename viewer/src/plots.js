// The linked time plots beside the scene (uPlot: drawn on canvas, fast on 5 runs x 15,770
// samples, with a shared hover cursor): errors of E in x, y, z [mm], roll, pitch and yaw errors
// [deg] (e = eta_d - eta_E as logged, docs/figures.md) and the largest thruster force [N] of
// each run. A line marks the replay's time; clicking a plot jumps there.
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import { scaleSetters } from './data.js';

const PANELS = [
  { title: 'e_x of E [mm]', column: 0, scale: 1e3 },
  { title: 'e_y of E [mm]', column: 1, scale: 1e3 },
  { title: 'e_z of E [mm]', column: 2, scale: 1e3 },
  { title: 'roll error e_phi [deg]', column: 3, scale: 180 / Math.PI },
  { title: 'pitch error e_theta [deg]', column: 4, scale: 180 / Math.PI },
  { title: 'yaw error e_psi [deg]', column: 5, scale: 180 / Math.PI },
  { title: 'largest |thruster force| [N]', thrust: true },
];

/** The common time axis: the longest run's times when every run's are a prefix of it. */
function timeAxis(runs) {
  const longest = runs.reduce((a, r) => (r.samples > a.samples ? r : a), runs[0]);
  const prefix = runs.every((r) => r.t.every((v, i) => v === longest.t[i]));
  return prefix ? { t: Array.from(longest.t), index: (r, i) => i } : null;
}

function series(run, panel) {
  const n = run.samples;
  const out = new Array(n);
  if (panel.thrust) {
    const k = run.vehicle.thrusters.length;
    for (let i = 0; i < n; i++) {
      let m = 0;
      for (let j = 0; j < k; j++) m = Math.max(m, Math.abs(run.thrust[k * i + j]));
      out[i] = Number.isFinite(m) ? m : null;
    }
  } else {
    for (let i = 0; i < n; i++) {
      const v = run.error[6 * i + panel.column] * panel.scale;
      out[i] = Number.isFinite(v) ? v : null;
    }
  }
  return out;
}

export class TimePlots {
  constructor(container, data, onSeek) {
    this.container = container;
    this.plots = [];
    this.cursors = [];
    const runs = data.runs;
    const axis = timeAxis(runs);
    const width = Math.max(200, container.clientWidth - 8);
    for (const panel of PANELS) {
      const ys = runs.map((run) => series(run, panel));
      // The y range of the runs that set the scale; a diverging run is clipped and named.
      const peak = (run) => ys[runs.indexOf(run)].reduce((m, v) => (v === null ? m : Math.max(m, Math.abs(v))), 0);
      const setters = scaleSetters(runs, peak);
      let lo = Infinity;
      let hi = -Infinity;
      for (const run of setters) for (const v of ys[runs.indexOf(run)]) if (v !== null) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
      if (!(hi > lo)) { lo -= 1; hi += 1; }
      const pad = 0.06 * (hi - lo);
      const off = runs.filter((r) => !setters.includes(r)).map((r) => `${r.label} off scale, peak ${peak(r).toPrecision(3)}`);
      let table;
      if (axis) {
        table = [axis.t];
        runs.forEach((run, k) => {
          const y = ys[k];
          y.length = axis.t.length; // shorter runs end in gaps
          for (let i = run.samples; i < axis.t.length; i++) y[i] = null;
          table.push(y);
        });
      } else {
        table = uPlot.join(runs.map((run, k) => [Array.from(run.t), ys[k]]));
      }
      const opts = {
        title: off.length ? `${panel.title} (${off.join('; ')})` : panel.title,
        width,
        height: 118,
        legend: { show: false },
        cursor: { sync: { key: 'handy-replay' }, drag: { x: false, y: false } },
        scales: { x: { time: false }, y: { range: [lo - pad, hi + pad] } },
        axes: [{ size: 28, font: '10px sans-serif' }, { size: 46, font: '10px sans-serif' }],
        series: [{ label: 't [s]' }, ...runs.map((run) => ({
          label: run.label,
          stroke: run.color,
          width: 1.2,
          dash: run.duplicate ? [6, 3] : undefined,
          spanGaps: false,
        }))],
      };
      const element = document.createElement('div');
      element.className = 'plot';
      container.appendChild(element);
      const plot = new uPlot(opts, table, element);
      const cursor = document.createElement('div');
      cursor.className = 'time-cursor';
      plot.over.appendChild(cursor);
      plot.over.addEventListener('click', (e) => {
        const t = plot.posToVal(e.offsetX, 'x');
        if (Number.isFinite(t)) onSeek(t);
      });
      this.plots.push(plot);
      this.cursors.push(cursor);
    }
    this.runs = runs;
  }

  /** Shows or hides a run's lines (series index = run index + 1). */
  setVisible(index, visible) {
    for (const p of this.plots) p.setSeries(index + 1, { show: visible });
  }

  /** Moves the time line of every plot to t. */
  setTime(t) {
    for (let k = 0; k < this.plots.length; k++) {
      const x = this.plots[k].valToPos(t, 'x');
      this.cursors[k].style.transform = `translateX(${Math.round(x)}px)`;
    }
  }

  resize() {
    const width = Math.max(200, this.container.clientWidth - 8);
    for (const p of this.plots) p.setSize({ width, height: 118 });
  }
}
