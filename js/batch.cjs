'use strict';
// rl.batch (contract v1.1): flat Float64Arrays of n items, looped in C++.
//
// Zero-copy buffers (alloc) live in wasm memory and are passed as pointers:
// nothing is copied. Plain Float64Arrays are copied into reusable scratch
// space in wasm memory and the result copied back out: one copy each way,
// a cache-sized chunk at a time.

const { SEQUENCES: SEQUENCE_NAMES } = require('./wire.gen.cjs');

// calls: the module's exports (js/wire.cjs rawExports), w: the wire and io
// where its buffer starts in HEAPF64 (a sequence travels there as a choice,
// as for the single functions);
// errors: js/wire.cjs's rotlabError and wrongType, failure the Error of a
// failed call of the core.
function makeBatch(core, { calls, w, io, failure, rotlabError, wrongType }) {
  const fail = (code, fn, argument, more) => rotlabError(code, { function: `batch.${fn}`, argument, ...more });
  const live = new Set();

  // {length, array, free()}; the pointer is read-only and the cached view
  // private, so nothing a caller sets can make the core read or write out of
  // bounds.
  class Buffer {
    #length;
    #ptr;
    #block;
    #view = null;
    constructor(length) {
      // wasm32 memory is at most 4 GiB; malloc also refuses what it cannot give.
      // malloc's blocks are only 8-byte aligned, and the kernels move two
      // numbers at a time (16-byte SIMD loads and stores): from an 8-byte
      // boundary every fourth of them straddles a cache line. So the block
      // is 7 numbers longer and the buffer starts at its first 64-byte
      // (cache line) boundary.
      const block = length * 8 + 56 < 2 ** 32 ? calls._rl_allocDoubles(length + 7) >>> 0 : 0;
      if (!block) throw fail('BATCH_OUT_OF_MEMORY', 'alloc', 'length', { length });
      this.#length = length;
      this.#block = block;
      this.#ptr = block + ((64 - (block % 64)) % 64);
      live.add(this);
    }
    get length() {
      return this.#length;
    }
    get ptr() {
      return this.#ptr;
    }
    // Made again when memory has grown (the old ArrayBuffer is then detached).
    get array() {
      if (!live.has(this)) throw fail('BATCH_BUFFER_FREED', 'alloc', 'buffer');
      if (!this.#view || this.#view.buffer !== core.HEAPF64.buffer)
        this.#view = new Float64Array(core.HEAPF64.buffer, this.#ptr, this.#length);
      return this.#view;
    }
    free() {
      if (!live.has(this)) throw fail('BATCH_FREED_TWICE', 'alloc', 'buffer');
      live.delete(this);
      calls._rl_freeDoubles(this.#block);
      this.#view = null;
    }
  }

  // Scratch space for plain arrays, one slot per argument position, grown as needed.
  const scratch = [];
  function scratchSlot(fn, slot, length) {
    if (!scratch[slot] || scratch[slot].length < length) {
      // Allocate before freeing: if this fails, the old slot stays valid.
      let fresh;
      try {
        fresh = new Buffer(Math.max(length, 64));
      } catch {
        throw fail('BATCH_OUT_OF_MEMORY', fn, 'scratch', { length });
      }
      if (scratch[slot]) scratch[slot].free();
      scratch[slot] = fresh;
    }
    return scratch[slot];
  }

  const isArray = (x) => x instanceof Float64Array;

  // A view into the module's own memory (a buffer's .array, or a part of it)
  // would be detached if a scratch allocation grew the memory.
  const inWasmMemory = (x) => isArray(x) && x.buffer === core.HEAPF64.buffer;

  // An input argument: the array or buffer, its numbers per item and item count.
  function input(fn, name, x, per, slot) {
    if (x instanceof Buffer) {
      if (!live.has(x)) throw fail('BATCH_BUFFER_FREED', fn, name);
    } else if (!isArray(x)) {
      throw wrongType(`batch.${fn}`, name, 'float64array', x);
    }
    if (x.length % per !== 0) throw fail('BATCH_LENGTH_NOT_MULTIPLE', fn, name, { length: x.length, per });
    return { x: inWasmMemory(x) ? x.slice() : x, per, n: x.length / per, slot, fn };
  }

  function sameCount(fn, args, names) {
    for (let i = 1; i < args.length; i++)
      if (args[i].n !== args[0].n)
        throw fail('BATCH_COUNTS_DIFFER', fn, names[i], { count: args[i].n, other: names[0], otherCount: args[0].n });
  }

  function checkOut(fn, out, n, length) {
    if (out === undefined) return;
    if (!(out instanceof Buffer) && !isArray(out)) throw wrongType(`batch.${fn}`, 'out', 'float64array', out);
    if (out instanceof Buffer && !live.has(out)) throw fail('BATCH_BUFFER_FREED', fn, 'out');
    if (out.length !== length) throw fail('BATCH_OUT_LENGTH', fn, 'out', { length: out.length, count: n, needed: length });
    if (inWasmMemory(out)) throw fail('BATCH_OUT_VIEW', fn, 'out');
  }

  // Plain arrays go through wasm memory in chunks of about this many bytes
  // (inputs and output together): a chunk copied in is still in the core's
  // cache (L2) when the kernel reads it, and its results when they are
  // copied out, so the copies cost one pass over the caller's arrays
  // instead of two more over main memory, and the scratch space stays small.
  const CHUNK_BYTES = 1 << 18;

  // Items first .. first + count of every argument and of out, through
  // scratch for the plain arrays; call(ptrs..., outPtr, count) is the core's
  // status. Scratch is allocated before anything is copied (an allocation
  // may grow, and so replace, the memory's ArrayBuffer).
  function runPart(fn, args, outPer, out, call, first, count) {
    const ptrs = args.map((a) => (a.x instanceof Buffer ? a.x.ptr + 8 * first * a.per : scratchSlot(fn, a.slot, count * a.per).ptr));
    const outPtr = out instanceof Buffer ? out.ptr + 8 * first * outPer : scratchSlot(fn, 3, count * outPer).ptr;
    const heap = core.HEAPF64;
    args.forEach((a, i) => {
      if (!(a.x instanceof Buffer)) heap.set(count === a.n ? a.x : a.x.subarray(first * a.per, (first + count) * a.per), ptrs[i] / 8);
    });
    const status = call(...ptrs, outPtr, count);
    if (status === 0 && !(out instanceof Buffer)) out.set(heap.subarray(outPtr / 8, outPtr / 8 + count * outPer), first * outPer);
    return status;
  }

  // Runs the core over all n items and delivers the result into out or a new array.
  function run(fn, args, n, outPer, out, call) {
    const length = n * outPer;
    checkOut(fn, out, n, length);
    const result = out || new Float64Array(length);
    const perItem = 8 * (outPer + args.reduce((k, a) => k + a.per, 0));
    const chunk =
      args.every((a) => a.x instanceof Buffer) && result instanceof Buffer ? n : Math.max(64, Math.floor(CHUNK_BYTES / perItem));
    // At least one part, also for n = 0 (the core still checks seq).
    for (let first = 0; first === 0 || first < n; first += chunk) {
      if (runPart(fn, args, outPer, result, call, first, Math.min(chunk, n - first)) === 0) continue;
      // The core names the bad item by its index in the part it was given:
      // all the items again in one part, for the message with the caller's index.
      if (first > 0 && runPart(fn, args, outPer, result, call, 0, n) === 0) throw fail('BATCH_INTERNAL', fn, 'items');
      throw failure();
    }
    return result;
  }

  // The sequence into io for the next call (a failed call overwrites io).
  const SEQUENCES = new Map(SEQUENCE_NAMES.map((s, i) => [s, i]));
  const seqArg = (fn, seq) => {
    w.begin();
    w.choice(io, SEQUENCES, `batch.${fn}`, 'seq', seq);
  };

  return Object.freeze({
    alloc(length) {
      if (!Number.isInteger(length) || length < 0) throw fail('BATCH_ALLOC_LENGTH', 'alloc', 'length');
      return new Buffer(length);
    },
    quatFromEuler(seq, angles, out) {
      const fn = 'quatFromEuler';
      const a = input(fn, 'angles', angles, 3, 0);
      return run(fn, [a], a.n, 4, out, (pa, po, k) => (seqArg(fn, seq), calls._rl_batchQuatFromEuler(pa, po, k)));
    },
    eulerFromQuat(quats, seq, out) {
      const fn = 'eulerFromQuat';
      const q = input(fn, 'quats', quats, 4, 0);
      return run(fn, [q], q.n, 3, out, (pq, po, k) => (seqArg(fn, seq), calls._rl_batchEulerFromQuat(pq, po, k)));
    },
    matrixFromQuat(quats, out) {
      const fn = 'matrixFromQuat';
      const q = input(fn, 'quats', quats, 4, 0);
      return run(fn, [q], q.n, 9, out, (pq, po, k) => calls._rl_batchMatrixFromQuat(pq, po, k));
    },
    quatFromMatrix(matrices, out) {
      const fn = 'quatFromMatrix';
      const m = input(fn, 'matrices', matrices, 9, 0);
      return run(fn, [m], m.n, 4, out, (pm, po, k) => calls._rl_batchQuatFromMatrix(pm, po, k));
    },
    slerp(q0s, q1s, t, out) {
      const fn = 'slerp';
      const a = input(fn, 'q0s', q0s, 4, 0);
      const b = input(fn, 'q1s', q1s, 4, 1);
      sameCount(fn, [a, b], ['q1s', 'q0s'].reverse());
      if (typeof t === 'number') return run(fn, [a, b], a.n, 4, out, (p0, p1, po, k) => calls._rl_batchSlerp(p0, p1, 0, t, po, k));
      if (!(t instanceof Buffer) && !isArray(t)) throw wrongType(`batch.${fn}`, 't', 'number-or-float64array', t);
      const ts = input(fn, 't', t, 1, 2);
      sameCount(fn, [a, ts], ['q0s', 't']);
      return run(fn, [a, b, ts], a.n, 4, out, (p0, p1, pt, po, k) => calls._rl_batchSlerp(p0, p1, pt, 0, po, k));
    },
    rotateVectors(quats, vectors, out) {
      const fn = 'rotateVectors';
      const q = input(fn, 'quats', quats, 4, 0);
      const v = input(fn, 'vectors', vectors, 3, 1);
      sameCount(fn, [q, v], ['quats', 'vectors']);
      return run(fn, [q, v], q.n, 3, out, (pq, pv, po, k) => calls._rl_batchRotateVectors(pq, pv, po, k));
    },
  });
}

module.exports = { makeBatch };
