#!/usr/bin/env bash
# The installed package works (ctest: package_install; docs/install.md). Installs the build into a
# temporary prefix, then, from outside the source tree:
#   1. the layout: CLI, data, plot scripts, library, headers, CMake package, Python packages;
#   2. `handy --version`;
#   3. an outside project (tests/package/outside) finds the package with find_package(handy),
#      links handy::core, runs the paper task from the installed scenario, and prints the same
#      numbers as the build tree's handy;
#   4. the installed handy runs a shipped scenario and a study by bare name, from the installed
#      data folder, draws the study's figures with the installed plot scripts, and (when the
#      viewer page was built) writes a replay page with the installed page;
#   5. the installed Python module imports from PREFIX/lib/python3/dist-packages and runs.
# usage: install_test.sh BUILD_DIR SOURCE_DIR VERSION
set -euo pipefail
BUILD=$(cd "$1" && pwd)
SOURCE=$(cd "$2" && pwd)
VERSION=$3
WORK=$(mktemp -d /tmp/handy-install-test.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
PREFIX=$WORK/prefix
fail() { echo "install_test: FAIL: $*" >&2; exit 1; }
step() { echo "install_test: $*"; }
unset HANDY_DATA_DIR HANDY_PLOT_SCRIPT HANDY_SWEEP_PLOT_SCRIPT PYTHONPATH

step "cmake --install $BUILD --prefix $PREFIX"
cmake --install "$BUILD" --prefix "$PREFIX" >"$WORK/install.log"

# 1. Layout.
PY=$PREFIX/lib/python3/dist-packages
for f in bin/handy share/handy/vehicles/rsm.yaml share/handy/scenarios/paper-hp.yaml \
  share/handy/studies/paper.yaml share/handy/scripts/plot_run.py share/handy/scripts/plot_study.py \
  share/handy/scripts/plot_sweep.py lib/libhandy_core.a include/handy/guidance/handy_matrix.h \
  include/handy/common/version.h lib/cmake/handy/handyConfig.cmake \
  lib/cmake/handy/handyConfigVersion.cmake lib/cmake/handy/handyTargets.cmake \
  lib/python3/dist-packages/handy_plots/__init__.py; do
  [ -e "$PREFIX/$f" ] || fail "$f is not installed"
done
VIEWER=0
if [ -f "$BUILD/viewer/handy-viewer.html" ]; then
  VIEWER=1
  [ -f "$PREFIX/share/handy/viewer/handy-viewer.html" ] || fail "the viewer page is not installed"
fi
step "layout ok ($(find "$PREFIX" -type f | wc -l) files)"

# Everything below runs from a folder outside the source tree, so that nothing is found there.
cd "$WORK"

# 2. --version.
got=$("$PREFIX/bin/handy" --version)
[ "$got" = "handy $VERSION" ] || fail "handy --version printed '$got', expected 'handy $VERSION'"
step "handy --version: $got"

# 3. The outside project against the installed package.
LAUNCHER=()
if command -v ccache >/dev/null; then LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S "$SOURCE/tests/package/outside" -B "$WORK/outside" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$PREFIX" "${LAUNCHER[@]}" >"$WORK/outside-configure.log" ||
  { cat "$WORK/outside-configure.log"; fail "the outside project does not configure"; }
cmake --build "$WORK/outside" >"$WORK/outside-build.log" ||
  { cat "$WORK/outside-build.log"; fail "the outside project does not build"; }
out=$("$WORK/outside/outside")
echo "$out" | sed 's/^/  outside: /'
# The build tree's handy on the same scenario, for the number to compare.
"$BUILD/handy" run "$SOURCE/scenarios/paper-hr.yaml" --out "$WORK/ref" >/dev/null
ref=$(/usr/bin/python3 -c 'import json,sys; m=json.load(open(sys.argv[1])); print("%.2f" % (1e3*m["max_abs_e_y_m"]))' "$WORK/ref/metrics.json")
# grep reads a here-string, not a pipe: grep -q stops at the first match, and with pipefail
# the writer's SIGPIPE would fail the line at random.
grep -qx "handy $VERSION" <<<"$out" || fail "the outside project printed another version"
grep -qx "H(yaw, sway) = 5.000000" <<<"$out" || fail "H(yaw, sway) is not 1/e_x = 5 (eq. 22)"
grep -qx "paper-hr: 15770 steps, peak |e_y| of E $ref mm" <<<"$out" ||
  fail "the outside project's paper-hr run differs from the build tree's ($ref mm)"
step "outside project: find_package(handy), handy::core, paper-hr $ref mm as the build tree"

# 4. The installed handy finds shipped data by bare name and its plot scripts.
"$PREFIX/bin/handy" run paper-hp --out "$WORK/run" >"$WORK/run.log" ||
  { cat "$WORK/run.log"; fail "handy run paper-hp (bare name) failed"; }
[ -f "$WORK/run/metrics.json" ] || fail "handy run paper-hp wrote no metrics.json"
"$PREFIX/bin/handy" check rsm --speed 0.25 >/dev/null || fail "handy check rsm (bare name) failed"
"$PREFIX/bin/handy" compare parallel-convergence --out "$WORK/study" >"$WORK/study.log" 2>&1 ||
  { cat "$WORK/study.log"; fail "handy compare parallel-convergence (bare name) failed"; }
ls "$WORK/study/figures/"*.png >/dev/null 2>&1 ||
  { cat "$WORK/study.log"; fail "the installed plot script drew no figure"; }
step "installed handy: run paper-hp, check rsm, compare parallel-convergence with $(ls "$WORK/study/figures/"*.png | wc -l) figures"
if [ "$VIEWER" = 1 ]; then
  "$PREFIX/bin/handy" view "$WORK/run" --out "$WORK/replay.html" >"$WORK/view.log" 2>&1 ||
    { cat "$WORK/view.log"; fail "the installed handy view cannot find its page"; }
  [ -s "$WORK/replay.html" ] || fail "handy view wrote no page"
  step "installed handy view: the page from share/handy/viewer"
fi

# 5. The installed Python module.
if ls "$BUILD"/python/handy/_handy*.so >/dev/null 2>&1; then
  PYTHONPATH=$PY /usr/bin/python3 - "$PY" "$PREFIX/share/handy/scenarios/paper-hr.yaml" "$ref" <<'EOF' || fail "the installed Python module does not work"
import os, sys
import handy, handy_plots
py, scenario, ref = sys.argv[1:]
for m in (handy, handy_plots):
    assert os.path.realpath(m.__file__).startswith(os.path.realpath(py)), m.__file__
r = handy.run_scenario(scenario)
got = "%.2f" % (1e3 * r.metrics["max_abs_e_y_m"])
assert got == ref, (got, ref)
print("install_test: Python: import handy from %s, paper-hr %s mm" % (os.path.dirname(handy.__file__), got))
EOF
else
  step "the Python module was not built: not checked"
fi
echo "install_test: all checks passed"
