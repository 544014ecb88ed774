// One colour per controller, the map of docs/figures.md ("One colour per controller") and
// python/handy_plots/colors.py, so that a run has the same colour in the replay as in every
// figure (tests/viewer/colors_test.mjs checks the two maps are equal).
export const CONTROLLER_COLORS = {
  H_p: '#9467bd', // purple: roll compensates sway
  H_r: '#d62728', // red: yaw compensates sway (paper Figs. 10-11)
  LOS: '#1f77b4', // blue (paper Figs. 10-11)
  SMC: '#2ca02c', // green (paper Figs. 10-11)
  'no-H': '#7f7f7f', // grey: no compensation (parallel convergence, Fig. 6)
  ILOS: '#17becf', // cyan
  ALOS: '#8c564b', // brown
  H_q: '#e377c2', // pink: pitch compensates heave
  other: '#bcbd22', // olive: anything else
};

/**
 * The colour key of a run from its metrics.json controller and solution, and a LOS run's
 * controller.integral (as handy_plots.runs.controller_key).
 */
export function controllerKey(controller, solution, integral) {
  const kind = String(controller || '').toLowerCase();
  const sol = String(solution || '').toLowerCase();
  if (kind === 'handy') return { roll: 'H_p', yaw: 'H_r', pitch: 'H_q', none: 'no-H' }[sol] || 'other';
  if (kind === 'los') {
    if (sol.endsWith('ilos')) return 'ILOS';
    if (sol.endsWith('alos')) return 'ALOS';
    const law = String(integral || '').toLowerCase();
    if (law === 'ilos' || law === 'alos') return law.toUpperCase();
    return 'LOS';
  }
  if (kind === 'smc') return 'SMC';
  return 'other';
}

export function colorFor(key) {
  return CONTROLLER_COLORS[key] || CONTROLLER_COLORS.other;
}
