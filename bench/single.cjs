'use strict';
// One call of RotLab's rl.X(...) against three.js and gl-matrix doing the
// same work, each returning a new result object as a user's code would:
// ns per call, and RotLab's time over the faster peer's (goal <= 2, issue 10);
// analyze and the text parsers against their own goals (<= 5 us, <= 2 us).
//
//   node bench/single.cjs [--root DIR] [--reps 7] [--ms 40] [--only REGEX] [--json FILE]
//
// --root DIR loads the package in DIR (another worktree: require(DIR).loadRotLab()),
// so whoever changes the JS <-> wasm boundary can time their build with this file.
// About 30 s. The cases are in bench/single_cases.cjs.
const fs = require('fs');
const os = require('os');
const path = require('path');
const { cases } = require('./single_cases.cjs');

function args() {
  const a = { root: path.join(__dirname, '..'), reps: 7, ms: 40, only: null, json: null };
  const v = process.argv.slice(2);
  for (let i = 0; i < v.length; i++) {
    const k = v[i];
    if (k === '--root') a.root = path.resolve(v[++i]);
    else if (k === '--reps') a.reps = Number(v[++i]);
    else if (k === '--ms') a.ms = Number(v[++i]);
    else if (k === '--only') a.only = new RegExp(v[++i]);
    else if (k === '--json') a.json = path.resolve(v[++i]);
    else throw new Error(`single: unknown argument ${k}`);
  }
  return a;
}

// Inputs are K different items, taken in turn (i & MASK), so the JIT sees
// varied data and cannot fold one constant input.
const K = 1024;
const MASK = K - 1;

// A loop of its own for every (case, implementation): compiled from its own
// source text, each has its own type feedback, so the call f(...) inside
// stays monomorphic and can be inlined, as in a user's code that calls one
// function in a loop. Every result is kept (keep[j]), so each result object
// is really made, and a checksum of the kept results is printed at the end,
// so nothing is dead code.
function makeLoop(f, keep) {
  // eslint-disable-next-line no-new-func
  return new Function(
    'f',
    'keep',
    'MASK',
    'return function run(count) { for (let i = 0; i < count; i++) { const j = i & MASK; keep[j] = f(j); } };',
  )(f, keep, MASK);
}

function cpuNs() {
  const c = process.cpuUsage();
  return (c.user + c.system) * 1000;
}

// CPU time of this process (see docs/benchmarks.md, "Machine and noise"), ns per call.
function timeOnce(loop, count) {
  const c0 = cpuNs();
  const t0 = process.hrtime.bigint();
  loop(count);
  const wall = Number(process.hrtime.bigint() - t0) / count;
  return { cpu: (cpuNs() - c0) / count, wall };
}

// The number of calls that takes about ms milliseconds (after a warm-up).
function calibrate(loop, ms) {
  let count = 256;
  for (;;) {
    const t0 = process.hrtime.bigint();
    loop(count);
    const el = Number(process.hrtime.bigint() - t0) / 1e6;
    if (el >= ms / 4 || count > 1e8) return Math.max(256, Math.round((count * ms) / Math.max(el, 1e-3)));
    count *= 4;
  }
}

function median(xs) {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : 0.5 * (s[m - 1] + s[m]);
}

function shuffle(xs, seed) {
  let s = seed >>> 0;
  for (let i = xs.length - 1; i > 0; i--) {
    s = (Math.imul(s, 1103515245) + 12345) >>> 0;
    const j = s % (i + 1);
    [xs[i], xs[j]] = [xs[j], xs[i]];
  }
  return xs;
}

// Every peer must compute what RotLab computes (to 1e-12 on the first 64
// inputs) before anything is timed.
function checkAgreement(c) {
  for (const p of c.peers) {
    for (let j = 0; j < 64; j++) {
      const a = c.rotlab.ref(c.rotlab.f(j)),
        b = p.ref(p.f(j));
      const d = c.compare(a, b);
      if (!(d <= 1e-12))
        throw new Error(
          `single: ${p.name} disagrees with RotLab on ${c.label}, input ${j}: ${JSON.stringify(a)} vs ${JSON.stringify(b)} (difference ${d})`,
        );
    }
  }
}

function measure(list, a) {
  const tasks = [];
  for (const c of list)
    for (const impl of [c.rotlab, ...c.peers]) {
      const keep = new Array(K).fill(null);
      impl.keep = keep;
      impl.run = makeLoop(impl.f, keep);
      impl.samples = [];
      tasks.push(impl);
    }
  for (const t of tasks) t.run(4 * K); // first tier-up
  for (const t of tasks) t.count = calibrate(t.run, a.ms);
  for (let rep = 0; rep < a.reps; rep++) {
    for (const t of shuffle([...tasks], 7 + rep)) t.samples.push(timeOnce(t.run, t.count));
    if (!a.quiet) process.stderr.write(`\r  single calls: repetition ${rep + 1}/${a.reps}`);
  }
  if (!a.quiet) process.stderr.write('\n');
  let checksum = 0;
  for (const t of tasks) for (let j = 0; j < K; j += 17) checksum += t.checksum(t.keep[j]);
  return checksum;
}

function summarize(c, reps) {
  const stat = (impl) => {
    const cpu = impl.samples.map((s) => s.cpu);
    return {
      name: impl.name,
      median: median(cpu),
      min: Math.min(...cpu),
      max: Math.max(...cpu),
      wall: median(impl.samples.map((s) => s.wall)),
    };
  };
  const row = { key: c.key, label: c.label, rotlab: stat(c.rotlab), peers: c.peers.map(stat), note: c.note || null };
  if (c.peers.length) {
    const best = row.peers.reduce((x, y) => (y.median < x.median ? y : x));
    row.fasterPeer = best.name;
    row.ratio = row.rotlab.median / best.median;
    // The ratio repetition by repetition (both timed in the same repetition):
    // how noisy the comparison was.
    const bestImpl = c.peers[row.peers.indexOf(best)];
    const per = [];
    for (let r = 0; r < reps; r++) per.push(c.rotlab.samples[r].cpu / bestImpl.samples[r].cpu);
    row.ratioMin = Math.min(...per);
    row.ratioMax = Math.max(...per);
    row.goal = '≤ 2';
    row.ok = row.ratio <= 2;
  } else {
    row.goal = `≤ ${c.goalNs / 1000} µs`;
    row.ok = row.rotlab.median <= c.goalNs;
  }
  return row;
}

const fmt = (x) => (x >= 100 ? x.toFixed(0) : x >= 10 ? x.toFixed(1) : x.toFixed(2));

function print(rows) {
  const peerNames = ['three.js', 'gl-matrix', 'plain JS'];
  const head = ['function', 'RotLab', ...peerNames, 'RotLab / faster', 'goal', ''];
  const lines = rows.map((r) => {
    const peer = (n) => {
      const p = r.peers.find((x) => x.name.startsWith(n));
      return p ? fmt(p.median) : '—';
    };
    return [
      r.label,
      fmt(r.rotlab.median),
      ...peerNames.map(peer),
      r.ratio !== undefined ? `${r.ratio.toFixed(2)} (${r.ratioMin.toFixed(2)}–${r.ratioMax.toFixed(2)})` : '—',
      r.goal,
      r.ok ? 'pass' : 'FAIL',
    ];
  });
  const w = head.map((h, k) => Math.max(h.length, ...lines.map((l) => String(l[k]).length)));
  const line = (cells) => cells.map((x, k) => (k === 0 ? String(x).padEnd(w[k]) : String(x).padStart(w[k]))).join('  ');
  console.log('ns per call (CPU time, median of the repetitions); ratio: median (range over repetitions)');
  console.log(line(head));
  for (const l of lines) console.log(line(l));
}

async function run(a) {
  const started = Date.now();
  const THREE = await import('three');
  const glm = require('gl-matrix');
  const rl = await require(a.root).loadRotLab();
  let list = cases({ rl, THREE, glm, K });
  if (a.only) list = list.filter((c) => a.only.test(c.key) || a.only.test(c.label));
  for (const c of list) checkAgreement(c);
  const load0 = os.loadavg();
  const checksum = measure(list, a);
  const rows = list.map((c) => summarize(c, a.reps));
  return {
    rows,
    reps: a.reps,
    ms: a.ms,
    inputs: K,
    checksum,
    root: a.root,
    loadBefore: load0,
    loadAfter: os.loadavg(),
    seconds: (Date.now() - started) / 1000,
  };
}

async function main() {
  const a = args();
  const result = await run(a);
  print(result.rows);
  console.log(
    `\nsingle: ${result.seconds.toFixed(0)} s, ${a.reps} repetitions of about ${a.ms} ms each; load average ${result.loadBefore.map((x) => x.toFixed(1)).join(' ')} before, ${result.loadAfter.map((x) => x.toFixed(1)).join(' ')} after; checksum ${result.checksum.toPrecision(6)}`,
  );
  if (a.json) fs.writeFileSync(a.json, JSON.stringify(result, null, 1));
}

if (require.main === module) {
  main().catch((e) => {
    console.error(e.stack || String(e));
    process.exit(1);
  });
}

module.exports = { run, print };
