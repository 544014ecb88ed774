// The replay colours a run as every figure does: viewer/src/colors.js holds the same map as
// python/handy_plots/colors.py (docs/figures.md, "One colour per controller"), and the same
// controller keys as handy_plots.runs.controller_key.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { CONTROLLER_COLORS, controllerKey, colorFor } from '../../viewer/src/colors.js';

test('the colour map equals python/handy_plots/colors.py', () => {
  const py = readFileSync(new URL('../../python/handy_plots/colors.py', import.meta.url), 'utf8');
  const block = py.slice(py.indexOf('CONTROLLER_COLORS = {'), py.indexOf('}', py.indexOf('CONTROLLER_COLORS = {')));
  const pyMap = Object.fromEntries([...block.matchAll(/"([^"]+)":\s*"(#[0-9a-fA-F]{6})"/g)].map((m) => [m[1], m[2]]));
  assert.ok(Object.keys(pyMap).length >= 9, 'parsed the Python map');
  assert.deepEqual(CONTROLLER_COLORS, pyMap);
});

test('controller keys as handy_plots.runs.controller_key', () => {
  assert.equal(controllerKey('handy', 'roll'), 'H_p');
  assert.equal(controllerKey('handy', 'yaw'), 'H_r');
  assert.equal(controllerKey('handy', 'pitch'), 'H_q');
  assert.equal(controllerKey('handy', 'none'), 'no-H');
  assert.equal(controllerKey('handy', 'roll+pitch'), 'other');
  assert.equal(controllerKey('los', 'los'), 'LOS');
  assert.equal(controllerKey('los', 'los-ilos'), 'ILOS');
  assert.equal(controllerKey('los', 'los-none', 'alos'), 'ALOS');
  assert.equal(controllerKey('los', 'los-none', 'none'), 'LOS');
  assert.equal(controllerKey('smc', 'smc'), 'SMC');
  assert.equal(controllerKey('open_loop', ''), 'other');
  assert.equal(colorFor('H_r'), '#d62728');
  assert.equal(colorFor('nothing'), CONTROLLER_COLORS.other);
});
