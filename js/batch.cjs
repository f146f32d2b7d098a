'use strict';
// rl.batch (contract v1.1): flat Float64Arrays of n items, looped in C++.
//
// Zero-copy buffers (alloc) live in wasm memory and are passed as pointers:
// nothing is copied. Plain Float64Arrays are copied into reusable scratch
// space in wasm memory and the result copied back out: one copy each way.

function makeBatch(core, failure) {
  const live = new Set();

  // {length, array, free()}; the pointer is read-only and the cached view
  // private, so nothing a caller sets can make the core read or write out of
  // bounds.
  class Buffer {
    #length;
    #ptr;
    #view = null;
    constructor(length) {
      // wasm32 memory is at most 4 GiB; malloc also refuses what it cannot give.
      const ptr = length * 8 < 2 ** 32 ? core.allocDoubles(length) : 0;
      if (!ptr && length > 0) throw new Error(`batch.alloc: out of memory for ${length} numbers`);
      this.#length = length;
      this.#ptr = ptr;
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
      if (!live.has(this)) throw new Error('batch: this buffer has been freed');
      if (!this.#view || this.#view.buffer !== core.HEAPF64.buffer) this.#view = new Float64Array(core.HEAPF64.buffer, this.#ptr, this.#length);
      return this.#view;
    }
    free() {
      if (!live.has(this)) throw new Error('batch: this buffer has already been freed');
      live.delete(this);
      core.freeDoubles(this.#ptr);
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
        throw new Error(`batch.${fn}: out of memory for ${length} numbers`);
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

  // An input argument: its pointer in wasm memory and its item count.
  function input(fn, name, x, per, slot) {
    if (x instanceof Buffer) {
      if (!live.has(x)) throw new Error(`batch.${fn}: ${name} is a buffer that has been freed`);
    } else if (!isArray(x)) {
      throw new Error(`batch.${fn}: ${name} must be a Float64Array or a buffer from rl.batch.alloc`);
    }
    if (x.length % per !== 0) throw new Error(`batch.${fn}: ${name} has length ${x.length}, which is not a multiple of ${per}`);
    return { x: inWasmMemory(x) ? x.slice() : x, n: x.length / per, slot, fn };
  }

  // Copies plain arrays in (after every allocation, since one may grow memory).
  function pointers(args) {
    const ptrs = args.map((a) => (a.x instanceof Buffer ? a.x.ptr : scratchSlot(a.fn, a.slot, a.x.length).ptr));
    for (let i = 0; i < args.length; i++) if (!(args[i].x instanceof Buffer)) core.HEAPF64.set(args[i].x, ptrs[i] / 8);
    return ptrs;
  }

  function sameCount(fn, args, names) {
    for (let i = 1; i < args.length; i++)
      if (args[i].n !== args[0].n) throw new Error(`batch.${fn}: ${names[i]} has ${args[i].n} items but ${names[0]} has ${args[0].n}`);
  }

  // Runs call(ptrs..., outPtr) and delivers the result into out or a new array.
  function run(fn, args, n, outPer, out, call) {
    const length = n * outPer;
    if (out !== undefined) {
      if (!(out instanceof Buffer) && !isArray(out)) throw new Error(`batch.${fn}: out must be a Float64Array or a buffer from rl.batch.alloc`);
      if (out instanceof Buffer && !live.has(out)) throw new Error(`batch.${fn}: out is a buffer that has been freed`);
      if (out.length !== length) throw new Error(`batch.${fn}: out has length ${out.length}, but ${n} items need ${length}`);
      if (inWasmMemory(out)) throw new Error(`batch.${fn}: pass the buffer itself as out, not its .array`);
    }
    const outPtr = out instanceof Buffer ? out.ptr : scratchSlot(fn, 3, length).ptr;
    const ptrs = pointers(args);
    if (call(...ptrs, outPtr) !== 0) throw failure();
    if (out instanceof Buffer) return out;
    const result = out || new Float64Array(length);
    result.set(core.HEAPF64.subarray(outPtr / 8, outPtr / 8 + length));
    return result;
  }

  const seqArg = (fn, seq) => {
    if (typeof seq !== 'string') throw new Error(`batch.${fn}: seq must be a string such as 'XYZ'`);
    return seq;
  };

  return Object.freeze({
    alloc(length) {
      if (!Number.isInteger(length) || length < 0) throw new Error('batch.alloc: length must be a non-negative integer');
      return new Buffer(length);
    },
    quatFromEuler(seq, angles, out) {
      const fn = 'quatFromEuler';
      const a = input(fn, 'angles', angles, 3, 0);
      return run(fn, [a], a.n, 4, out, (pa, po) => core.batchQuatFromEuler(seqArg(fn, seq), pa, po, a.n));
    },
    eulerFromQuat(quats, seq, out) {
      const fn = 'eulerFromQuat';
      const q = input(fn, 'quats', quats, 4, 0);
      return run(fn, [q], q.n, 3, out, (pq, po) => core.batchEulerFromQuat(pq, seqArg(fn, seq), po, q.n));
    },
    matrixFromQuat(quats, out) {
      const fn = 'matrixFromQuat';
      const q = input(fn, 'quats', quats, 4, 0);
      return run(fn, [q], q.n, 9, out, (pq, po) => core.batchMatrixFromQuat(pq, po, q.n));
    },
    quatFromMatrix(matrices, out) {
      const fn = 'quatFromMatrix';
      const m = input(fn, 'matrices', matrices, 9, 0);
      return run(fn, [m], m.n, 4, out, (pm, po) => core.batchQuatFromMatrix(pm, po, m.n));
    },
    slerp(q0s, q1s, t, out) {
      const fn = 'slerp';
      const a = input(fn, 'q0s', q0s, 4, 0);
      const b = input(fn, 'q1s', q1s, 4, 1);
      sameCount(fn, [a, b], ['q1s', 'q0s'].reverse());
      if (typeof t === 'number') return run(fn, [a, b], a.n, 4, out, (p0, p1, po) => core.batchSlerp(p0, p1, 0, t, po, a.n));
      if (!(t instanceof Buffer) && !isArray(t)) throw new Error(`batch.${fn}: t must be a number, a Float64Array or a buffer from rl.batch.alloc`);
      const ts = input(fn, 't', t, 1, 2);
      sameCount(fn, [a, ts], ['q0s', 't']);
      return run(fn, [a, b, ts], a.n, 4, out, (p0, p1, pt, po) => core.batchSlerp(p0, p1, pt, 0, po, a.n));
    },
    rotateVectors(quats, vectors, out) {
      const fn = 'rotateVectors';
      const q = input(fn, 'quats', quats, 4, 0);
      const v = input(fn, 'vectors', vectors, 3, 1);
      sameCount(fn, [q, v], ['quats', 'vectors']);
      return run(fn, [q, v], q.n, 3, out, (pq, pv, po) => core.batchRotateVectors(pq, pv, po, q.n));
    },
  });
}

module.exports = { makeBatch };
