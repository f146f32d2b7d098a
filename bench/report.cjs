'use strict';
// Writes docs/benchmarks.md and docs/benchmarks.png from one bench/run.cjs
// result (bulk runs combined, and the single-call table of bench/single.cjs).
const fs = require('fs');
const path = require('path');
const { execFileSync } = require('child_process');

const fmt = (x) => (x >= 100 ? x.toFixed(0) : x >= 10 ? x.toFixed(1) : x.toFixed(2));
const table = (head, rows) => [
  `| ${head.join(' | ')} |`,
  `| ${head.map((h, k) => (k ? '---:' : '---')).join(' | ')} |`,
  ...rows.map((r) => `| ${r.join(' | ')} |`),
];

function singleSection(s) {
  const peers = ['three.js', 'gl-matrix', 'plain JS'];
  const cell = (r, n) => {
    const p = r.peers.find((x) => x.name === n);
    return p ? fmt(p.median) : '—';
  };
  const rows = s.rows.map((r) => [
    `\`${r.label}\``,
    fmt(r.rotlab.median),
    ...peers.map((n) => cell(r, n)),
    r.ratio !== undefined ? `**${r.ratio.toFixed(2)}** (${r.ratioMin.toFixed(2)}–${r.ratioMax.toFixed(2)})` : '—',
    r.goal,
    r.ok ? 'pass' : '**fail**',
  ]);
  const notes = s.rows.filter((r) => r.note).map((r) => `- \`${r.label}\`: ${r.note}.`);
  return [
    '## Single calls (issue 10)',
    '',
    `\`node bench/single.cjs\` (its own process; ${s.seconds.toFixed(0)} s): ns per call, CPU time, median of ${s.reps} interleaved repetitions of about ${s.ms} ms each; the ratio is RotLab's time over the faster peer's, in brackets its range over the repetitions (both timed in the same repetition). Goal: ratio ≤ 2; \`analyze\` ≤ 5 µs, the parsers ≤ 2 µs.`,
    '',
    ...table(['function', 'RotLab', 'three.js', 'gl-matrix', 'plain JS', 'RotLab / faster peer', 'goal', ''], rows),
    '',
    "- Each call returns a new object, as a user's code would: `rl.quatFromEuler('ZYX', [a, b, c])`, `new THREE.Quaternion().setFromEuler(new THREE.Euler(c, b, a, 'ZYX'))`, `quat.fromEuler(quat.create(), c°, b°, a°, 'zyx')` (gl-matrix takes degrees: the conversion is in the timed call), `new THREE.Matrix4().makeRotationFromQuaternion(q)`, `mat3.fromQuat(mat3.create(), q)`, `new THREE.Euler().setFromRotationMatrix(m, 'ZYX')`, `new THREE.Quaternion().slerpQuaternions(a, b, t)`, `v.clone().applyQuaternion(q)`, `vec3.transformQuat(vec3.create(), v, q)`, `new THREE.Quaternion().multiplyQuaternions(a, b)`, `quat.getAxisAngle(axis, q)` with a new `axis`, `new THREE.Quaternion().setFromAxisAngle(axis, angle)`, `quat.setAxisAngle(quat.create(), axis, angle)`.",
    ...notes,
    `- Inputs: ${s.inputs} different random inputs per function (unit quaternions from normalised Gaussian 4-vectors, angles uniform in (−π, π], matrices of those quaternions, Gaussian vectors, unit axes), made before timing in each library's own types (three.js objects, gl-matrix \`Float64Array\`s via \`glMatrix.setMatrixArrayType(Float64Array)\`, RotLab's \`{w, x, y, z}\` and arrays), taken in turn so the JIT cannot fold a constant input. Every result is kept in a ring of ${s.inputs} and a checksum of them printed, so no call is dead code. Each (function, library) has its own loop, compiled from its own source text, so every call site stays monomorphic.`,
    "- Before timing, every peer's results on the first 64 inputs agree with RotLab's to 1e-12 (quaternions modulo sign; gl-matrix's axis-angle, whose angle is in [0, 2π], as (−axis, 2π − angle)).",
    '- `analyze` of each input kind with the default options; the parsers on short typed texts: numbers such as `0.7071`, `1.2500*pi`, `sqrt(3)/2`, `45deg`, `atan2(0.5, 1)`; vectors `0.5, -1, 2`, `0.5 -1 2`, `[0.5, pi/3, 0]`; matrices of four decimals, one row per `;`, or as nested brackets.',
    '',
  ];
}

function bulkSection(result) {
  const ops = result.ops;
  const L = [];
  L.push('## Bulk (rl.batch)');
  L.push('');
  L.push(
    `Measured as an outside checker does: ${result.runs} separate runs (processes), each loading the module afresh, making the data, warming up and timing ${result.reps} interleaved repetitions (every (operation, implementation) pair once per repetition, in a shuffled order, and the native program once); n = ${result.n.toLocaleString('en')} items per operation (${result.perItemN.toLocaleString('en')} for "one call per item"). A run's number is its median; the table gives the median of the runs, in brackets the lowest and highest run. ns per item, CPU time.`,
  );
  L.push('');
  L.push(
    ...table(
      ['implementation', ...ops.map(([, l]) => l)],
      result.rows.map((r) => [r.name, ...ops.map(([op]) => `${fmt(r.median[op])} (${fmt(r.runMin[op])}–${fmt(r.runMax[op])})`)]),
    ),
  );
  L.push('');
  L.push('![ns per item, log scale](benchmarks.png)');
  L.push('');
  const goals = (issue) =>
    table(
      ['goal', 'median of the runs', "runs' range", 'target', ''],
      result.goals
        .filter((g) => g.issue === issue)
        .map((g) => [
          g.goal,
          g.value.toFixed(2),
          `${g.min.toFixed(2)}–${g.max.toFixed(2)}`,
          g.target,
          g.ok ? (g.allRuns ? 'met (every run)' : 'met by the median, **not by every run**') : '**not met**',
        ]),
    );
  L.push('### Goals (issue 10)', '', ...goals(10), '');
  L.push('### Goals kept from issue 4', '', ...goals(4), '');
  L.push(
    'Speed-ups are the faster peer\'s time divided by RotLab\'s; "within 1.25× of the streaming floor" is RotLab zero-copy time divided by the floor\'s; "within 1.3× of native" is RotLab zero-copy time divided by native time. Each goal is computed run by run; the table gives the median and the range of the runs\' values.',
  );
  L.push('');
  return L;
}

const TIMED = [
  '### The streaming floor',
  '',
  "`wasm streaming floor` (bench/floor.cpp, built by bench/setup.sh with `emcc -O3 -msimd128` as a standalone module with its own memory): for each operation, one pass that reads every input byte and writes every output byte of that operation (quaternion → matrix: 32 B in, 72 B out per item; rotate vectors: 32 + 24 B in, 24 B out), two items at a time in 16-byte wasm SIMD loads and stores as the kernels move them, with one f64x2 add per output register so that every load feeds a store, and nothing else. Its arrays are 64-byte aligned, as `rl.batch.alloc` buffers are, and as large as the operation's (n items, far beyond the caches). No code that reads its inputs and writes its outputs can be faster, so a memory-bound kernel is judged by its time over this floor. Stores allocate their cache lines (wasm has no non-temporal stores), so writes cost about twice their bytes in traffic, for the floor as for the kernels.",
  '',
  '### What is timed',
  '',
  "- Inputs: Euler angles uniform in (−π, π]³ (sequence `XYZ`, intrinsic: Rx(a) Ry(b) Rz(c)); unit quaternions from normalised Gaussian 4-vectors; matrices made from them; slerp between two independent random quaternions with t uniform in [0, 1) per item; Gaussian vectors rotated by one quaternion each. Every implementation reads flat `Float64Array`s and writes a preallocated flat `Float64Array`; inputs in each peer's own layout (x,y,z,w quaternions; gl-matrix matrices column-major; gl-matrix Euler angles in degrees) are prepared before timing.",
  '- **RotLab batch, zero-copy**: `rl.batch.*` with every input and `out` a buffer from `rl.batch.alloc` (no copies).',
  '- **RotLab batch, Float64Array (copies)**: the same with plain `Float64Array`s and a preallocated `out`: every number copied into wasm memory and every result out, a chunk of about 256 KB at a time (js/batch.cjs).',
  '- **RotLab one call per item**: the contract v1 functions (`rl.quatFromEuler`, `rl.matrixFromQuat`, `rl.quatFromMatrix`, `rl.slerp`, `rl.rotateVector`), building their argument shapes in the loop (the single-call table above measures these calls one by one).',
  '- **three.js**: one `Euler`, `Quaternion`, `Matrix4`, `Vector3` reused: `Quaternion.setFromEuler`, `Matrix4.makeRotationFromQuaternion`, `Quaternion.setFromRotationMatrix`, `Quaternion.slerpFlat` (on the flat arrays directly; faster than `slerpQuaternions`), `Vector3.applyQuaternion`.',
  "- **gl-matrix**: `quat.fromEuler(out, x°, y°, z°, 'xyz')` (its `'xyz'` is q = qx qy qz, our intrinsic XYZ), `mat3.fromQuat`, `quat.fromMat3`, `quat.slerp`, `vec3.transformQuat`, each item copied into and out of reused `Float64Array` scratch arrays.",
  '- **native C++**: the same core sources (cpp/rotlab/*.cpp, cpp/api/*.cpp) and flags as the wasm build (`-std=c++17 -O3 -fno-exceptions -fno-fast-math -ffp-contract=off`), calling `rotlab::api::batch::*` (bench/native_bench.cpp): the same kernels, with pairs of items in SSE2 lanes where the wasm build uses wasm SIMD f64x2 (`cpp/rotlab/lanes.hpp`).',
  "- Before timing, every implementation's output is checked against RotLab's (modulo q vs −q), so all rows compute the same thing.",
  '',
];

function noiseSection(result) {
  const m = result.machine;
  const ops = result.ops;
  return [
    '## Machine and noise',
    '',
    `${m.cpu}, ${m.cpus} CPUs; Node ${m.node} (V8 ${m.v8}); ${m.emcc}; ${m.gxx}; three.js ${m.three}; gl-matrix ${m.glMatrix}.`,
    `Load average ${m.loadBefore.map((x) => x.toFixed(1)).join(' / ')} at the start and ${m.loadAfter.map((x) => x.toFixed(1)).join(' / ')} at the end (1 / 5 / 15 min)${result.single ? `; ${result.single.loadBefore[0].toFixed(1)} / ${result.single.loadAfter[0].toFixed(1)} (1 min) around the single-call table` : ''}. On 2 CPUs, a load above 1 means other processes took turns on the cores and shared their caches and memory bandwidth during the run.`,
    '',
    'The time per call is the CPU time this process used (user + system, `process.cpuUsage` in Node, `CLOCK_PROCESS_CPUTIME_ID` natively), not wall time: on a shared machine other processes take turns on the same cores and wall time then mostly measures them. CPU time still varies with cache and core sharing, so compare rows of the same run rather than absolute numbers across machines; on an idle machine CPU and wall time agree. Spread of all repetitions of all runs (fastest – slowest, ns per item):',
    '',
    ...table(
      ['implementation', ...ops.map(([, l]) => l)],
      result.rows.map((r) => [r.name, ...ops.map(([op]) => `${fmt(r.repMin[op])} – ${fmt(r.repMax[op])}`)]),
    ),
    '',
    'Median wall time (ns per item), for comparison:',
    '',
    ...table(
      ['implementation', ...ops.map(([, l]) => l)],
      result.rows.map((r) => [r.name, ...ops.map(([op]) => fmt(r.wall[op]))]),
    ),
    '',
  ];
}

const RERUN = [
  '## Rerun',
  '',
  '```sh',
  'npm run bench                        # installs what is missing, builds, runs all of it, writes this page',
  'node bench/single.cjs                # the single-call table alone, about 30 s',
  "node bench/single.cjs --root ../other-worktree --only slerp   # another checkout's build, some functions",
  'node bench/run.cjs --runs 1 --n 200000 --reps 3 --no-docs --no-single   # a quick look at the bulk table',
  'node bench/variants/compare.cjs --min build/variants/a/wasm build/wasm  # two builds, one process, interleaved',
  '```',
  '',
  '`npm run bench` runs bench/setup.sh (scripts/setup.sh, `scripts/build.sh wasm`, g++ -O3 for build/bench/native_bench, emcc for build/bench/floor.wasm), then bench/run.cjs, which starts bench/single.cjs and the bulk runs as child processes; the raw numbers go to build/bench/results.json (the runs to build/bench/run-*.json, the single calls to build/bench/single.json) and the chart is drawn by bench/chart.py (python3-matplotlib).',
  '',
];

function write(result, root) {
  const docs = path.join(root, 'docs');
  fs.mkdirSync(docs, { recursive: true });
  const m = result.machine;
  const profile = path.join(__dirname, 'profile.md');
  const L = [
    '# Benchmarks',
    '',
    'Written by `npm run bench` (bench/run.cjs, bench/report.cjs; the profile notes come from bench/profile.md); do not edit by hand.',
    `Last run: ${m.date.slice(0, 16).replace('T', ' ')} UTC, ${m.seconds.toFixed(0)} s.`,
    '',
    ...(result.single ? singleSection(result.single) : []),
    ...bulkSection(result),
    ...TIMED,
    ...(fs.existsSync(profile) ? [fs.readFileSync(profile, 'utf8').trim(), ''] : []),
    ...noiseSection(result),
    ...RERUN,
  ];
  fs.writeFileSync(path.join(docs, 'benchmarks.md'), L.join('\n'));
  const json = path.join(root, 'build', 'bench', 'results.json');
  execFileSync('/usr/bin/python3', [path.join(__dirname, 'chart.py'), json, path.join(docs, 'benchmarks.png')], { stdio: 'inherit' });
}

module.exports = { write };
