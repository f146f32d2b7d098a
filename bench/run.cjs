'use strict';
// npm run bench: RotLab (wasm) against three.js, gl-matrix, the same C++
// core compiled natively and the streaming floor, on n random rotations per
// operation; and the single-call table (bench/single.cjs).
//
//   node bench/run.cjs [--runs 3] [--n 1000000] [--reps 5] [--per-item-n 100000]
//                      [--module DIR] [--label NAME] [--only rotlab] [--no-docs] [--no-single]
//
// As an outside checker measures: the bulk numbers come from --runs separate
// processes (each loads the module afresh, makes the data, warms up and
// times --reps interleaved repetitions: every (operation, implementation)
// pair once per repetition in a shuffled order, and the native program
// once); a run's number is its median, and the table gives the median of the
// runs and their spread (lowest - highest run). Goals are judged run by run.
//
// --module DIR loads DIR/rotlab_core.{js,wasm} instead of build/wasm (to
// compare build variants); --only rotlab skips the peers.
const fs = require('fs');
const os = require('os');
const path = require('path');
const { execFileSync, spawnSync } = require('child_process');
const { OPS, rng, makeData, implementations } = require('./bulk_impls.cjs');

const ROOT = path.join(__dirname, '..');
const { makeApi } = require(path.join(ROOT, 'js', 'api.cjs'));

function args() {
  const a = {
    runs: 3,
    n: 1e6,
    reps: 5,
    perItemN: 1e5,
    module: path.join(ROOT, 'build', 'wasm'),
    label: null,
    only: null,
    docs: true,
    single: true,
    worker: null,
  };
  const v = process.argv.slice(2);
  for (let i = 0; i < v.length; i++) {
    const k = v[i];
    if (k === '--runs') a.runs = Number(v[++i]);
    else if (k === '--n') a.n = Number(v[++i]);
    else if (k === '--reps') a.reps = Number(v[++i]);
    else if (k === '--per-item-n') a.perItemN = Number(v[++i]);
    else if (k === '--module') a.module = path.resolve(v[++i]);
    else if (k === '--label') a.label = v[++i];
    else if (k === '--only') a.only = v[++i];
    else if (k === '--no-docs') a.docs = false;
    else if (k === '--no-single') a.single = false;
    else if (k === '--worker') a.worker = v[++i];
    else if (k === '--seed') a.seed = Number(v[++i]);
    else throw new Error(`bench: unknown argument ${k}`);
  }
  a.perItemN = Math.min(a.perItemN, a.n);
  if (a.module !== path.join(ROOT, 'build', 'wasm') || a.only) a.docs = a.single = false;
  return a;
}

async function loadModule(dir) {
  const create = require(path.join(dir, 'rotlab_core.js'));
  const wasmBinary = fs.readFileSync(path.join(dir, 'rotlab_core.wasm'));
  return makeApi(await create({ wasmBinary }));
}

// The implementations must agree with RotLab (modulo q vs -q), or the
// comparison would time different things.
function checkAgreement(impls, ops) {
  const ref = impls[0];
  for (const impl of impls.slice(1)) {
    if (!impl.result) continue;
    for (const [op] of ops) {
      const a = ref.result[op](),
        b = impl.result[op]();
      const per = op === 'quatToMatrix' ? 9 : op === 'rotateVectors' ? 3 : 4;
      const isQuat = per === 4;
      let worst = 0;
      const items = Math.min(b.length / per, a.length / per);
      for (let i = 0; i < items; i += 37) {
        let dp = 0,
          dm = 0;
        for (let k = 0; k < per; k++) {
          dp = Math.max(dp, Math.abs(a[per * i + k] - b[per * i + k]));
          dm = Math.max(dm, Math.abs(a[per * i + k] + b[per * i + k]));
        }
        worst = Math.max(worst, isQuat ? Math.min(dp, dm) : dp);
      }
      if (!(worst < 1e-9)) throw new Error(`bench: ${impl.name} disagrees with RotLab on ${op} (max difference ${worst})`);
    }
  }
}

function median(xs) {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : 0.5 * (s[m - 1] + s[m]);
}

// CPU time of this process during the call (user + system), in ns per item,
// and wall time. On a shared machine other processes take turns on the same
// cores; CPU time counts only the turns this process had, so it is the
// primary measure (on an idle machine the two agree).
function timeOnce(fn, n) {
  const c0 = process.cpuUsage();
  const t0 = process.hrtime.bigint();
  fn();
  const wall = Number(process.hrtime.bigint() - t0) / n;
  const c = process.cpuUsage(c0);
  return { cpu: ((c.user + c.system) * 1000) / n, wall };
}

function runNative(n) {
  const exe = path.join(ROOT, 'build', 'bench', 'native_bench');
  const r = spawnSync(exe, [String(n)], { encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`bench: ${exe} failed: ${r.stderr || r.error}`);
  return JSON.parse(r.stdout);
}

function version(cmd, argv) {
  try {
    return execFileSync(cmd, argv, { encoding: 'utf8', env: { ...process.env, NODE_PATH: '/usr/share/nodejs' } })
      .split('\n')[0]
      .trim();
  } catch {
    return '?';
  }
}

const fmt = (x) => (x >= 100 ? x.toFixed(0) : x >= 10 ? x.toFixed(1) : x.toFixed(2));

// One run (one process): warm-up, agreement check, reps interleaved
// repetitions; per (row, op) the median, min and max over the repetitions.
async function measureOnce(a) {
  const THREE = await import('three');
  const rl = await loadModule(a.module);
  const data = makeData(a.n, rl);
  let impls = await implementations(rl, THREE, data, a.perItemN);
  if (a.only === 'rotlab') impls = impls.filter((i) => i.key !== 'three' && i.key !== 'glmatrix');
  const withNative = !a.only && fs.existsSync(path.join(ROOT, 'build', 'bench', 'native_bench'));
  // Warm-up (JIT tiers, page faults), then the agreement check.
  for (const impl of impls) for (const [op] of OPS) impl.ops[op]();
  for (const impl of impls) for (const [op] of OPS) impl.ops[op]();
  checkAgreement(impls, OPS);
  const samples = {};
  for (const impl of impls) samples[impl.key] = Object.fromEntries(OPS.map(([op]) => [op, []]));
  if (withNative) samples.native = Object.fromEntries(OPS.map(([op]) => [op, []]));
  const order = rng(7 + (a.seed || 0));
  for (let rep = 0; rep < a.reps; rep++) {
    const tasks = [];
    for (const impl of impls) for (const [op] of OPS) tasks.push({ impl, op });
    if (withNative) tasks.push({ native: true });
    for (let i = tasks.length - 1; i > 0; i--) {
      const j = order.u32() % (i + 1);
      [tasks[i], tasks[j]] = [tasks[j], tasks[i]];
    }
    for (const t of tasks) {
      if (t.native) {
        const r = runNative(a.n);
        for (const [op] of OPS) samples.native[op].push(r[op]);
      } else samples[t.impl.key][t.op].push(timeOnce(t.impl.ops[t.op], t.impl.n));
    }
    process.stderr.write(`\r  bulk: repetition ${rep + 1}/${a.reps}`);
  }
  process.stderr.write('\n');
  const rows = [
    ...impls.map((i) => ({ key: i.key, name: i.name })),
    ...(withNative ? [{ key: 'native', name: 'native C++ (g++ -O3)' }] : []),
  ];
  return rows.map((row) => {
    const r = { ...row, median: {}, min: {}, max: {}, wall: {} };
    for (const [op] of OPS) {
      const s = samples[row.key][op].map((x) => x.cpu);
      r.median[op] = median(s);
      r.min[op] = Math.min(...s);
      r.max[op] = Math.max(...s);
      r.wall[op] = median(samples[row.key][op].map((x) => x.wall));
    }
    return r;
  });
}

// The goals of one run, from its rows (by key) of medians.
function goalsOf(rows) {
  const get = (k) => rows.find((r) => r.key === k);
  const zc = get('zeroCopy'),
    cp = get('copy'),
    fl = get('floor'),
    nat = get('native');
  const label = (op) => OPS.find((o) => o[0] === op)[1];
  const peer = (op) => Math.min(get('three').median[op], get('glmatrix').median[op]);
  const goals = [];
  const add = (issue, goal, value, target, ok) => goals.push({ issue, goal, value, target, ok });
  if (get('three') && get('glmatrix')) {
    add(10, 'zero-copy slerp ≥ 1.5× faster than the faster JS peer', peer('slerp') / zc.median.slerp, '≥ 1.5', (v) => v >= 1.5);
    add(
      10,
      'copying path of matrix → quaternion no slower than the faster JS peer',
      peer('matrixToQuat') / cp.median.matrixToQuat,
      '≥ 1.0',
      (v) => v >= 1,
    );
  }
  if (fl)
    for (const op of ['rotateVectors', 'quatToMatrix'])
      add(10, `zero-copy ${label(op)} within 1.25× of the streaming floor`, zc.median[op] / fl.median[op], '≤ 1.25', (v) => v <= 1.25);
  if (get('three') && get('glmatrix')) {
    for (const [op, l] of OPS)
      add(4, `zero-copy ≥ 1.5× faster than the faster JS peer: ${l}`, peer(op) / zc.median[op], '≥ 1.5', (v) => v >= 1.5);
    for (const op of ['eulerToQuat', 'matrixToQuat', 'slerp'])
      add(4, `copying path no slower than the faster JS peer: ${label(op)}`, peer(op) / cp.median[op], '≥ 1.0', (v) => v >= 1);
  }
  if (nat)
    for (const [op, l] of OPS) add(4, `zero-copy within 1.3× of native: ${l}`, zc.median[op] / nat.median[op], '≤ 1.3', (v) => v <= 1.3);
  return goals;
}

// The runs combined: per (row, op) the median of the runs' medians and their
// spread; per goal the median and range of the runs' values.
function combine(runs) {
  const rows = runs[0].map((row0) => {
    const mine = runs.map((run) => run.find((r) => r.key === row0.key));
    const r = { key: row0.key, name: row0.name, median: {}, runMin: {}, runMax: {}, repMin: {}, repMax: {}, wall: {}, runs: {} };
    for (const [op] of OPS) {
      const meds = mine.map((x) => x.median[op]);
      r.runs[op] = meds;
      r.median[op] = median(meds);
      r.runMin[op] = Math.min(...meds);
      r.runMax[op] = Math.max(...meds);
      r.repMin[op] = Math.min(...mine.map((x) => x.min[op]));
      r.repMax[op] = Math.max(...mine.map((x) => x.max[op]));
      r.wall[op] = median(mine.map((x) => x.wall[op]));
    }
    return r;
  });
  const perRun = runs.map(goalsOf);
  const goals = perRun[0].map((g, k) => {
    const vals = perRun.map((gs) => gs[k].value);
    const value = median(vals);
    return {
      issue: g.issue,
      goal: g.goal,
      target: g.target,
      value,
      min: Math.min(...vals),
      max: Math.max(...vals),
      ok: g.ok(value),
      allRuns: vals.every(g.ok),
    };
  });
  return { rows, goals };
}

function print(result) {
  const w = Math.max(...result.rows.map((r) => r.name.length));
  console.log(
    `\nbulk: ns per item, median of ${result.runs} runs (each the median of ${result.reps} repetitions), n = ${result.n}; in brackets the runs' spread`,
  );
  console.log(`${''.padEnd(w)}  ${OPS.map(([, l]) => l.padStart(26)).join('')}`);
  for (const r of result.rows)
    console.log(
      `${r.name.padEnd(w)}  ${OPS.map(([op]) => `${fmt(r.median[op])} (${fmt(r.runMin[op])}–${fmt(r.runMax[op])})`.padStart(26)).join('')}`,
    );
  console.log('\nGoals (value: median of the runs, in brackets their range)');
  for (const g of result.goals)
    console.log(
      `  ${g.ok ? (g.allRuns ? 'met    ' : 'met*   ') : 'NOT met'}  issue ${g.issue}: ${g.goal}: ${g.value.toFixed(2)} (${g.min.toFixed(2)}–${g.max.toFixed(2)}; ${g.target})`,
    );
  console.log('  (met* = met by the median but not by every run)');
}

function machine(load0, started) {
  return {
    cpu: os.cpus()[0].model,
    cpus: os.cpus().length,
    node: process.version,
    v8: process.versions.v8,
    emcc: version('emcc', ['--version']),
    gxx: version('g++', ['--version']),
    three: JSON.parse(fs.readFileSync(path.join(ROOT, 'node_modules', 'three', 'package.json'))).version,
    glMatrix: JSON.parse(fs.readFileSync(path.join(ROOT, 'node_modules', 'gl-matrix', 'package.json'))).version,
    loadBefore: load0,
    loadAfter: os.loadavg(),
    seconds: (Date.now() - started) / 1000,
    date: new Date().toISOString(),
  };
}

// Runs this file as --worker in a fresh process and returns its rows.
function spawnRun(a, k, outDir) {
  const file = path.join(outDir, `run-${k}.json`);
  const pass = ['--n', a.n, '--reps', a.reps, '--per-item-n', a.perItemN, '--module', a.module, ...(a.only ? ['--only', a.only] : [])].map(
    String,
  );
  console.log(`bench: run ${k + 1}/${a.runs} (a fresh process)`);
  const r = spawnSync(process.execPath, [__filename, ...pass, '--worker', file, '--seed', String(k)], { stdio: 'inherit' });
  if (r.status !== 0) throw new Error(`bench: run ${k + 1} failed`);
  return JSON.parse(fs.readFileSync(file, 'utf8'));
}

function spawnSingle(outDir) {
  const file = path.join(outDir, 'single.json');
  console.log('bench: single calls (bench/single.cjs, a fresh process)');
  // Its table is printed with the bulk one at the end; progress goes to stderr.
  const r = spawnSync(process.execPath, [path.join(__dirname, 'single.cjs'), '--json', file], { stdio: ['ignore', 'ignore', 'inherit'] });
  if (r.status !== 0) throw new Error('bench: bench/single.cjs failed');
  return JSON.parse(fs.readFileSync(file, 'utf8'));
}

async function main() {
  const a = args();
  if (a.worker) {
    fs.writeFileSync(a.worker, JSON.stringify(await measureOnce(a)));
    return;
  }
  const started = Date.now();
  const load0 = os.loadavg();
  const outDir = path.join(ROOT, 'build', 'bench');
  fs.mkdirSync(outDir, { recursive: true });
  console.log(
    `bench: ${a.runs} runs, n = ${a.n} items (${a.perItemN} for one call per item), ${a.reps} repetitions each, module ${path.relative(ROOT, a.module) || '.'}`,
  );
  const single = a.single ? spawnSingle(outDir) : null;
  const runs = [];
  for (let k = 0; k < a.runs; k++) runs.push(spawnRun(a, k, outDir));
  const result = { ...combine(runs), ops: OPS, n: a.n, perItemN: a.perItemN, reps: a.reps, runs: a.runs, single };
  if (single) require('./single.cjs').print(single.rows);
  print(result);
  result.machine = machine(load0, started);
  const tag = a.label || (a.docs ? 'results' : path.basename(a.module));
  fs.writeFileSync(path.join(outDir, `${tag}.json`), JSON.stringify(result, null, 1));
  console.log(
    `\nbench: ${result.machine.seconds.toFixed(0)} s; load average ${load0.map((x) => x.toFixed(1)).join(' ')} before, ${result.machine.loadAfter.map((x) => x.toFixed(1)).join(' ')} after`,
  );
  if (a.docs) {
    require('./report.cjs').write(result, ROOT);
    console.log('bench: wrote docs/benchmarks.md and docs/benchmarks.png');
  }
}

if (require.main === module) {
  main().catch((e) => {
    console.error(e.stack || String(e));
    process.exit(1);
  });
}

// For bench/variants/compare.cjs.
module.exports = {
  OPS,
  makeData,
  implementations: async (rl, d, perItemN) => implementations(rl, await import('three'), d, perItemN),
  loadModule,
  timeOnce,
  median,
};
