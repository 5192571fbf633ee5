#!/usr/bin/env bash
# The SDK and the framework as a user gets them:
# - from the build tree, as a new user would: `dexplan new-plugin` makes a plugin and prints the commands that build
#   and check it against the build tree (no install); they are run exactly as printed;
# - from an install: install dexplan into a temporary prefix, make one plugin of every kind from the templates
#   outside the source tree (with `dexplan new-plugin` and with new_plugin.cmake), build each against the installed
#   SDK with find_package(dexplan_sdk), run the installed dexplan-plugin-check on it, and load all four by name from
#   a task file with the installed dexplan; build examples/cpp_api out of tree against the installed framework
#   (find_package(dexplan)) and plan a task with it.
#   and, where the Python module is built, import the installed package with that Python, find the out-of-tree
#   plugins from plugin_paths with it and plan with the template robot.
#   run.sh <dexplan build dir> <scratch dir> [<CXX flags> <module linker flags> [<python>]]
# The flags are the dexplan build's own: a plugin must be built like the host (a sanitizer build changes Eigen's
# allocator, which the host's fingerprint check refuses). They reach the printed commands through CXXFLAGS and
# LDFLAGS, which CMake reads when it configures a new build folder.
set -euo pipefail
build=$1
work=$2
cxx_flags=${3:-}
link_flags=${4:-}
python=${5:-}
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix
plugins=$work/plugins
export CXXFLAGS="$cxx_flags" LDFLAGS="$link_flags"

echo "== a plugin against the build tree, with the commands dexplan new-plugin prints"
"$build/bin/dexplan" new-plugin robot tree_hand --dest "$work/tree" > "$work/tree.log" 2>&1 || { cat "$work/tree.log"; exit 1; }
printed=$(grep -A1 "Build and check it:" "$work/tree.log" | tail -1 | sed 's/^ *//')
echo "printed: $printed"
case "$printed" in
  "cmake -S $work/tree/tree_hand -B $work/tree/tree_hand/build -DCMAKE_PREFIX_PATH="*) ;;
  *) echo "dexplan new-plugin printed no build command with the prefix of this build tree" >&2; exit 1 ;;
esac
bash -c "$printed" > "$work/tree.build.log" 2>&1 || { cat "$work/tree.build.log"; exit 1; }
grep -q "100% tests passed" "$work/tree.build.log" || { cat "$work/tree.build.log"; exit 1; }

echo "== install into $prefix"
cmake --install "$build" --prefix "$prefix" > "$work/install.log"
test -f "$prefix/lib/cmake/dexplan_sdk/dexplan_sdkConfig.cmake"

echo "== instantiate the templates"
"$prefix/bin/dexplan" new-plugin robot my_hand --dest "$plugins"
"$prefix/bin/dexplan" new-plugin mechanics my_mechanics --dest "$plugins"
cmake -DKIND=task -DNAME=my_task -DDEST="$plugins" -P "$prefix/share/dexplan/templates/new_plugin.cmake"
cmake -DKIND=optimizer -DNAME=my_optimizer -DDEST="$plugins" -P "$prefix/share/dexplan/templates/new_plugin.cmake"
# Refuses to overwrite.
if "$prefix/bin/dexplan" new-plugin robot my_hand --dest "$plugins" 2> "$work/overwrite.log"; then
  echo "new-plugin overwrote an existing folder" >&2; exit 1
fi
tr -s "\n " "  " < "$work/overwrite.log" | grep -q "already exists"

paths=()
for name in my_hand my_mechanics my_task my_optimizer; do
  echo "== build $name against the installed SDK"
  cmake -S "$plugins/$name" -B "$plugins/$name/build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
    > "$work/$name.configure.log"
  cmake --build "$plugins/$name/build" -j 2 > "$work/$name.build.log"
  echo "== check $name"
  ctest --test-dir "$plugins/$name/build" --output-on-failure > "$work/$name.ctest.log" || { cat "$work/$name.ctest.log"; exit 1; }
  "$prefix/bin/dexplan-plugin-check" "$plugins/$name/build/lib/dexplan/plugins/lib$name.so" > "$work/$name.check.log" \
    || { cat "$work/$name.check.log"; exit 1; }
  grep -q "PASSED" "$work/$name.check.log"
  paths+=("$plugins/$name/build/lib/dexplan/plugins")
done

echo "== load them by name from a task file"
cat > "$work/task.yaml" <<YAML
plugin_paths: [${paths[0]}, ${paths[1]}, ${paths[2]}, ${paths[3]}]
object: {box: {size: [2, 2, 0.5]}, surface_points: 50}
environment: [{box: {size: [4, 4, 0.2], at: [0, 0, -0.1]}}]
physics: {friction: {robot: 0.7, environment: 0.2}, weight: [0, 0, -0.1, 0, 0, 0]}
robot: {plugin: my_hand, config: {fingers: 2}}
mechanics: {plugin: my_mechanics}
task: {plugin: my_task}
optimizer: {plugin: my_optimizer, config: {max_speed: 0.5}}
start: [0, 0, 0.25, 0, 0, 0, 1]
goal: [2.5, 0, 1.5, 0, -0.7071068, 0, 0.7071068]
YAML
"$prefix/bin/dexplan" plan --dry-run "$work/task.yaml" | tee "$work/plan.log"
grep -q "robot        my_hand  {fingers: 2" "$work/plan.log"
grep -q "optimizer    my_optimizer  {max_speed: 0.5" "$work/plan.log"
grep -q "The task and its plugins are valid." "$work/plan.log"

echo "== examples/cpp_api built against the installed framework"
cmake -S "$source_dir/examples/cpp_api" -B "$work/cpp_api" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  > "$work/cpp_api.configure.log" || { cat "$work/cpp_api.configure.log"; exit 1; }
cmake --build "$work/cpp_api" -j 2 > "$work/cpp_api.build.log" || { cat "$work/cpp_api.build.log"; exit 1; }
"$work/cpp_api/plan_a_task" "$source_dir/configs/pushing.yaml" "$work/cpp_api/plan" | tee "$work/cpp_api.log"
grep -q "ok: [0-9]* steps verified" "$work/cpp_api.log"
test -f "$work/cpp_api/plan/plan.json"

echo "== the installed dexplan lists them"
DEXPLAN_PLUGIN_PATH="$(IFS=:; echo "${paths[*]}")" "$prefix/bin/dexplan" plugins | tee "$work/plugins.log"
grep -q "robot      my_hand" "$work/plugins.log"
if [ -n "$python" ]; then
  echo "== the installed Python package, with the plugins from plugin_paths"
  module=$(find "$prefix" -name "_dexplan*.so" | head -1)
  test -n "$module" || { echo "the install put no Python module under $prefix" >&2; exit 1; }
  grep -q "the Python package is in $(dirname "$module")" "$work/install.log"
  (cd "$work" && PYTHONPATH="$(dirname "$(dirname "$module")")" "$python" - "$work/task.yaml" "${paths[0]}" <<'PY') \
    | tee "$work/python.log"
import sys
import dexplan
task_file, hand_dir = sys.argv[1], sys.argv[2]
ids = {p["id"] for p in dexplan.plugins(plugin_paths=[hand_dir])}
assert "my_hand" in ids, ids
# The installed plugins and the out-of-tree template robot, chosen by overrides.
task = dexplan.load_task(task_file, optimizer=None, mechanics={"plugin": "quasistatic"},
                         task={"plugin": "extrinsic_dexterity"}, goal=[1.0, 0, 0.25, 0, 0, 0, 1])
plan = dexplan.plan(task, threads=1, time_budget=20)
print("python:", dexplan.__file__, plan, dexplan.verify(plan).summary() if plan.found else plan.diagnosis["cause"])
assert plan.found and dexplan.verify(plan).ok
PY
  grep -q "python: $prefix.*ok: [0-9]* steps verified" "$work/python.log"
fi
echo "sdk_export: OK"
