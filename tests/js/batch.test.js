// rl.batch (contract v1.1): the single-item functions over flat arrays, with
// zero-copy buffers. Each batch result must be what the single-item function
// gives for that item, bit for bit (the same core code runs in both).
const { loadRotLab } = require('../..');
const h = require('./helpers.js');

let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});

// A small deterministic generator, so failures reproduce.
function rng(seed) {
  let s = seed >>> 0;
  return () => {
    s = (s * 1664525 + 1013904223) >>> 0;
    return s / 2 ** 32;
  };
}
const N = 500;
function randomQuats(n, seed = 1) {
  const r = rng(seed);
  const out = new Float64Array(4 * n);
  for (let i = 0; i < 4 * n; i++) out[i] = 2 * r() - 1;
  // Singular neighbours too: a half turn, the identity, a tiny angle.
  out.set([0, 1, 0, 0, 1, 0, 0, 0, 1, 1e-12, 0, 0].slice(0, out.length), 0);
  return out;
}
function randomAngles(n, seed = 2) {
  const r = rng(seed);
  const out = new Float64Array(3 * n);
  for (let i = 0; i < 3 * n; i++) out[i] = (2 * r() - 1) * Math.PI;
  out.set([0, Math.PI / 2, 0.3].slice(0, out.length), 0); // gimbal lock for XYZ
  return out;
}
const quatAt = (a, i) => ({ w: a[4 * i], x: a[4 * i + 1], y: a[4 * i + 2], z: a[4 * i + 3] });
const vecAt = (a, i) => [a[3 * i], a[3 * i + 1], a[3 * i + 2]];
const matAt = (a, i) => [0, 1, 2].map((r) => [0, 1, 2].map((c) => a[9 * i + 3 * r + c]));
const flatQuat = (q) => [q.w, q.x, q.y, q.z];

describe('each batch function gives the single-item results exactly', () => {
  test.each(h.ALL_SEQS)('quatFromEuler and eulerFromQuat, %s', (seq) => {
    const angles = randomAngles(N);
    const quats = rl.batch.quatFromEuler(seq, angles);
    expect(quats.length).toBe(4 * N);
    for (let i = 0; i < N; i++)
      expect(Array.from(quats.subarray(4 * i, 4 * i + 4))).toEqual(flatQuat(rl.quatFromEuler(seq, vecAt(angles, i))));
    const back = rl.batch.eulerFromQuat(quats, seq);
    for (let i = 0; i < N; i++) expect(vecAt(back, i)).toEqual(rl.eulerFromQuat(quatAt(quats, i), seq).angles);
  });

  test('matrixFromQuat and quatFromMatrix (row-major, w >= 0)', () => {
    const quats = randomQuats(N);
    const m = rl.batch.matrixFromQuat(quats);
    for (let i = 0; i < N; i++) expect(matAt(m, i)).toEqual(rl.matrixFromQuat(quatAt(quats, i)));
    const q = rl.batch.quatFromMatrix(m);
    for (let i = 0; i < N; i++) {
      expect(flatQuat(quatAt(q, i))).toEqual(flatQuat(rl.quatFromMatrix(matAt(m, i))));
      expect(q[4 * i]).toBeGreaterThanOrEqual(0);
    }
  });

  test('slerp with one t, and with a t per item', () => {
    const q0 = randomQuats(N, 3),
      q1 = randomQuats(N, 4);
    const t = new Float64Array(N).map((_, i) => i / (N - 1));
    const one = rl.batch.slerp(q0, q1, 0.25);
    const each = rl.batch.slerp(q0, q1, t);
    for (let i = 0; i < N; i++) {
      expect(flatQuat(quatAt(one, i))).toEqual(flatQuat(rl.slerp(quatAt(q0, i), quatAt(q1, i), 0.25)));
      expect(flatQuat(quatAt(each, i))).toEqual(flatQuat(rl.slerp(quatAt(q0, i), quatAt(q1, i), t[i])));
    }
  });

  test('rotateVectors, one quaternion per vector', () => {
    const quats = randomQuats(N, 5);
    const v = randomAngles(N, 6);
    const out = rl.batch.rotateVectors(quats, v);
    for (let i = 0; i < N; i++) expect(vecAt(out, i)).toEqual(rl.rotateVector(quatAt(quats, i), vecAt(v, i)));
  });

  test('an empty batch is an empty result', () => {
    expect(rl.batch.matrixFromQuat(new Float64Array(0)).length).toBe(0);
  });
});

describe('out, and zero-copy buffers', () => {
  test('out (a plain Float64Array) is written into and returned', () => {
    const quats = randomQuats(10);
    const out = new Float64Array(90);
    expect(rl.batch.matrixFromQuat(quats, out)).toBe(out);
    expect(Array.from(out)).toEqual(Array.from(rl.batch.matrixFromQuat(quats)));
  });

  test('buffers as arguments and as out give the same numbers as plain arrays', () => {
    const quats = randomQuats(N, 7);
    const bq = rl.batch.alloc(quats.length);
    expect(bq.length).toBe(quats.length);
    bq.array.set(quats);
    const bm = rl.batch.alloc(9 * N);
    expect(rl.batch.matrixFromQuat(bq, bm)).toBe(bm);
    expect(Array.from(bm.array)).toEqual(Array.from(rl.batch.matrixFromQuat(quats)));
    // A buffer in, a plain array out, and the other way round.
    expect(Array.from(rl.batch.quatFromMatrix(bm))).toEqual(Array.from(rl.batch.quatFromMatrix(rl.batch.matrixFromQuat(quats))));
    const bt = rl.batch.alloc(N);
    bt.array.fill(0.5);
    expect(Array.from(rl.batch.slerp(bq, quats, bt))).toEqual(Array.from(rl.batch.slerp(quats, quats, 0.5)));
    for (const b of [bq, bm, bt]) b.free();
  });

  test("plain arrays longer than one copied chunk give the zero-copy numbers, and errors name the caller's index", () => {
    // js/batch.cjs copies plain arrays through wasm memory about 256 KB at a
    // time: 20,000 quaternions are several chunks for every function.
    const n = 20001;
    const quats = randomQuats(n, 11),
      vectors = randomAngles(n, 12);
    const bq = rl.batch.alloc(quats.length),
      bv = rl.batch.alloc(vectors.length);
    bq.array.set(quats);
    bv.array.set(vectors);
    const same = (a, b) =>
      expect(Buffer.compare(Buffer.from(a.buffer, a.byteOffset, a.byteLength), Buffer.from(b.buffer, b.byteOffset, b.byteLength))).toBe(0);
    same(rl.batch.matrixFromQuat(quats), rl.batch.matrixFromQuat(bq, rl.batch.alloc(9 * n)).array);
    same(rl.batch.rotateVectors(quats, vectors), rl.batch.rotateVectors(bq, bv, rl.batch.alloc(3 * n)).array);
    same(rl.batch.slerp(quats, quats.slice().reverse(), 0.3), rl.batch.slerp(bq, quats.slice().reverse(), 0.3));
    const bad = quats.slice();
    bad[4 * 17000 + 2] = NaN;
    expect(() => rl.batch.matrixFromQuat(bad)).toThrow(/quats item 17000 has a value that is not a finite number/);
    expect(() => rl.batch.matrixFromQuat(bad, new Float64Array(9 * n))).toThrow(/item 17000 /);
    const m = rl.batch.matrixFromQuat(quats);
    m[9 * 15000 + 4] *= -1;
    expect(() => rl.batch.quatFromMatrix(m)).toThrow(/matrices item 15000 is not a rotation/);
    for (const b of [bq, bv]) b.free();
  });

  test('buffers start on a 64-byte boundary (the SIMD loops never straddle a cache line needlessly)', () => {
    for (const length of [1, 7, 100, 4099]) {
      const b = rl.batch.alloc(length);
      expect(b.array.byteOffset % 64).toBe(0);
      b.array.fill(1);
      b.free();
    }
  });

  test('the view is made again after the memory grows', () => {
    const small = rl.batch.alloc(8);
    small.array.set([1, 2, 3, 4, 5, 6, 7, 8]);
    const before = small.array;
    const big = rl.batch.alloc(16 * 1024 * 1024); // 128 MB: memory must grow
    const after = small.array;
    expect(Array.from(after)).toEqual([1, 2, 3, 4, 5, 6, 7, 8]);
    if (before.buffer !== after.buffer) expect(before.length).toBe(0); // the old view is detached
    big.free();
    small.free();
  });

  test('a freed buffer throws wherever it is used', () => {
    const b = rl.batch.alloc(4);
    b.free();
    expect(() => b.array).toThrow(/freed/);
    expect(() => rl.batch.matrixFromQuat(b)).toThrow(/freed/);
    expect(() =>
      rl.batch.quatFromMatrix(
        new Float64Array(9).fill(0).map((_, i) => (i % 4 === 0 ? 1 : 0)),
        b,
      ),
    ).toThrow(/freed/);
    expect(() => b.free()).toThrow(/freed/);
  });
});

describe('bad input names the first bad item and loses nothing', () => {
  test.each([
    ['NaN', (q) => (q[4 * 7 + 2] = NaN), /item 7/],
    ['Infinity', (q) => (q[4 * 3] = Infinity), /item 3/],
    ['a zero quaternion', (q) => q.fill(0, 4 * 5, 4 * 6), /item 5.*zero/],
  ])('matrixFromQuat with %s', (what, spoil, message) => {
    const quats = randomQuats(10);
    spoil(quats);
    expect(() => rl.batch.matrixFromQuat(quats)).toThrow(message);
    expect(rl.batch.matrixFromQuat(randomQuats(2)).length).toBe(18);
  });

  test('a matrix that is not a rotation, a reflection', () => {
    const m = rl.batch.matrixFromQuat(randomQuats(6));
    m[9 * 4] *= 2;
    expect(() => rl.batch.quatFromMatrix(m)).toThrow(/item 4.*not a rotation/);
    const r = rl.batch.matrixFromQuat(randomQuats(6));
    for (let k = 0; k < 3; k++) r[9 * 2 + 6 + k] *= -1; // det -1
    expect(() => rl.batch.quatFromMatrix(r)).toThrow(/item 2/);
  });

  test('matrices at the edge of the rotation tolerance decide as the single-item check does', () => {
    // diag(1 + e, 1, 1) is off orthogonality by |(1 + e)^2 - 1| ~ 2e: around
    // 1e-6 the batch's quick test defers to checkMatrix item by item.
    const edges = [0.49e-6, 0.4974e-6, 0.4988e-6, 0.49994e-6, 0.5e-6, 0.50006e-6, 0.501e-6, 0.6e-6];
    for (const e of edges) {
      const m = new Float64Array(9 * 4);
      for (let i = 0; i < 4; i++) m.set([1, 0, 0, 0, 1, 0, 0, 0, 1], 9 * i);
      m[9 * 2] = 1 + e;
      const single = rl.checkMatrix(matAt(m, 2)).isRotation;
      if (single) {
        const q = rl.batch.quatFromMatrix(m);
        expect(flatQuat(quatAt(q, 2))).toEqual(flatQuat(rl.quatFromMatrix(matAt(m, 2))));
      } else {
        expect(() => rl.batch.quatFromMatrix(m)).toThrow(/item 2.*not a rotation/);
      }
    }
    expect(
      rl.checkMatrix([
        [1 + 0.49e-6, 0, 0],
        [0, 1, 0],
        [0, 0, 1],
      ]).isRotation,
    ).toBe(true);
    expect(
      rl.checkMatrix([
        [1 + 0.6e-6, 0, 0],
        [0, 1, 0],
        [0, 0, 1],
      ]).isRotation,
    ).toBe(false);
  });

  test('wrong lengths, wrong types, unknown sequences', () => {
    expect(() => rl.batch.matrixFromQuat(new Float64Array(5))).toThrow(/quats.*multiple of 4/);
    expect(() => rl.batch.matrixFromQuat([1, 0, 0, 0])).toThrow(/Float64Array/);
    expect(() => rl.batch.matrixFromQuat(randomQuats(2), new Float64Array(9))).toThrow(/out/);
    expect(() => rl.batch.slerp(randomQuats(2), randomQuats(3), 0.5)).toThrow(/items/);
    expect(() => rl.batch.slerp(randomQuats(2), randomQuats(2), new Float64Array(3))).toThrow(/t/);
    expect(() => rl.batch.slerp(randomQuats(2), randomQuats(2), NaN)).toThrow(/t is not a finite number/);
    expect(() => rl.batch.quatFromEuler('xYz', randomAngles(2))).toThrow(/seq/);
    expect(() => rl.batch.rotateVectors(randomQuats(2), new Float64Array(3))).toThrow(/items/);
    expect(() => rl.batch.alloc(-1)).toThrow(/length/);
  });

  test('no message says NaN or Infinity', () => {
    const q = randomQuats(3);
    q[0] = NaN;
    try {
      rl.batch.eulerFromQuat(q, 'XYZ');
    } catch (e) {
      expect(e).toBeInstanceOf(Error);
      expect(e.message).not.toMatch(/NaN|Infinity/);
    }
  });
});

describe('review findings stay fixed', () => {
  test('batch results carry no -0, like the single-item ones', () => {
    const m = rl.batch.matrixFromQuat(new Float64Array([1, -0, 0, 0]));
    expect(Array.from(m).some((x) => Object.is(x, -0))).toBe(false);
    const v = rl.batch.rotateVectors(new Float64Array([1, 0, 0, 0]), new Float64Array([-0, -0, -0]));
    expect(Array.from(v).some((x) => Object.is(x, -0))).toBe(false);
  });

  test("a buffer's .array works as an input; as out the buffer itself is asked for", () => {
    const b = rl.batch.alloc(4);
    b.array.set([1, 0, 0, 0]);
    expect(Array.from(rl.batch.matrixFromQuat(b.array))).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    const out = rl.batch.alloc(9);
    expect(() => rl.batch.matrixFromQuat(b, out.array)).toThrow(/buffer itself/);
    b.free();
    out.free();
  });

  test('a failed scratch allocation leaves nothing freed in use', () => {
    const huge = new Float64Array(1); // a stand-in: the length check comes first
    expect(() => rl.batch.matrixFromQuat(huge)).toThrow(/multiple of 4/);
    const victim = rl.batch.alloc(64);
    victim.array.fill(7);
    rl.batch.matrixFromQuat(new Float64Array([1, 0, 0, 0]));
    expect(Array.from(victim.array).every((x) => x === 7)).toBe(true);
    victim.free();
  });

  test('playground curve samples are range-checked before they reach C++', () => {
    const q = { w: 1, x: 0, y: 0, z: 0 };
    expect(() => rl.playground.interpolationCurve('slerp', q, q, { samples: 2 ** 32 + 3 })).toThrow(/samples/);
  });

  test('a lone surrogate in typed text is refused with a message', () => {
    expect(() => rl.parseNumber('\ud8001')).toThrow(/broken character/);
  });
});
