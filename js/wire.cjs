'use strict';
// The JavaScript half of the wire (cpp/bindings/wire.hpp is the other):
// how each argument kind is checked for its JavaScript shape and written
// into io, how results, warnings and errors are read back. The functions
// themselves are generated from wire/schema.cjs into wire.gen.cjs, straight
// code with io offsets fixed, so that one call costs about what a wasm call
// and the result object cost: the common shapes (a {w, x, y, z}, an array
// of 3 numbers, of 3 such rows, a number) are tested there with the
// predicates below and written in place; anything else goes through the
// writers of w, which write what else is accepted (typed arrays) or throw
// the detailed Error. Indices into io count doubles from io[0].
//
// Shapes are checked here (only JavaScript can tell an array from an
// object); values — finiteness, zero quaternions, rotation-ness, names of
// sequences — in C++, once, for every caller.

const { CODES, TOKENS } = require('./wire.gen.cjs');
const { render } = require('./messages/index.cjs');

const RECEIVED = TOKENS.received;
// Doubles of io (cpp/bindings/wire.hpp: kIoSize).
const IO_SIZE = 512;
// Characters of one text argument (its UTF-8 must fit the core's arena).
const MAX_TEXT = 1 << 26;

function received(v) {
  if (v === null) return ['null', 0];
  if (Array.isArray(v)) return ['array', v.length];
  if (ArrayBuffer.isView(v)) return ['typed-array', v.length];
  const t = typeof v;
  if (RECEIVED.includes(t)) return [t, 0];
  return ['other', 0];
}

// An Error with its code and params (contract v1.2), its message the
// catalogue's English sentence.
function rotlabError(code, params) {
  const e = new Error(render(code, params, 'en'));
  e.code = code;
  e.params = params;
  return e;
}

function wrongType(fn, argument, expected, v) {
  const [what, length] = received(v);
  return rotlabError('WRONG_TYPE', { function: fn, argument, expected, received: what, length });
}

const allNumbers = (r) => typeof r[0] === 'number' && typeof r[1] === 'number' && typeof r[2] === 'number';

// Which row or entry of a matrix is not what it should be.
function badMatrix(fn, argument, m) {
  for (let i = 0; i < 3; i++) {
    const row = m[i];
    if (!isList(row, 3)) throw wrongType(fn, `${argument}[${i}]`, 'row', row);
    for (let j = 0; j < 3; j++) if (typeof row[j] !== 'number') throw wrongType(fn, `${argument}[${i}][${j}]`, 'number', row[j]);
  }
  throw new Error('unreachable');
}

const isList = (v, n) => (Array.isArray(v) || (ArrayBuffer.isView(v) && !(v instanceof DataView))) && v.length === n;

// The common shapes written at io[at], each a few comparisons, reading each
// property once; false for anything else (w.quat, w.vec3 and w.mat3 write
// what else is accepted, such as typed arrays, or throw the detailed Error).
// An array is never a quaternion, whatever properties it has.
function putQuat(io, at, q) {
  if (q === null || typeof q !== 'object' || Array.isArray(q)) return false;
  const qw = q.w,
    qx = q.x,
    qy = q.y,
    qz = q.z;
  if (typeof qw !== 'number' || typeof qx !== 'number' || typeof qy !== 'number' || typeof qz !== 'number') return false;
  io[at] = qw;
  io[at + 1] = qx;
  io[at + 2] = qy;
  io[at + 3] = qz;
  return true;
}
function putVec3(io, at, v) {
  if (!Array.isArray(v) || v.length !== 3) return false;
  const v0 = v[0],
    v1 = v[1],
    v2 = v[2];
  if (typeof v0 !== 'number' || typeof v1 !== 'number' || typeof v2 !== 'number') return false;
  io[at] = v0;
  io[at + 1] = v1;
  io[at + 2] = v2;
  return true;
}
const putMat3 = (io, at, m) =>
  Array.isArray(m) && m.length === 3 && putVec3(io, at, m[0]) && putVec3(io, at + 3, m[1]) && putVec3(io, at + 6, m[2]);

// A message record read from io: its params by the code's schema entry.
function paramsOf(code, numbers, texts) {
  const params = {};
  let n = 0;
  let t = 0;
  for (const [name, type] of code.params) {
    const [base, list] = type.split(':');
    if (base === 'text') params[name] = texts[t++];
    else if (base === 'vec3') params[name] = [numbers[n++], numbers[n++], numbers[n++]];
    else if (base === 'bool') params[name] = numbers[n++] !== 0;
    else if (base === 'seq') params[name] = SEQ_NAMES[numbers[n++]];
    else if (base === 'token') params[name] = TOKENS[list][numbers[n++]];
    else params[name] = numbers[n++];
  }
  return params;
}
let SEQ_NAMES = null;

// The module's exports themselves, not the glue's wrappers: in Emscripten
// 3.1.6 Module._f is a wrapper that looks Module.asm's minified name up on
// every call until its first call replaces it. The wrapper's source names
// the export; where it cannot be read, the wrapper is used as it is.
function rawExports(core) {
  const out = {};
  for (const key of Object.keys(core)) {
    if (!key.startsWith('_rl_')) continue;
    const m = /Module\["asm"\]\["(\w+)"\]/.exec(String(core[key]));
    out[key] = (m && core.asm && typeof core.asm[m[1]] === 'function' && core.asm[m[1]]) || core[key];
  }
  return out;
}

function makeWire(core) {
  SEQ_NAMES = require('./wire.gen.cjs').SEQUENCES;
  const x = rawExports(core);
  const B = x._rl_io() / 8;
  const decoder = new TextDecoder();
  const encoder = new TextEncoder();
  let arena = x._rl_textArena(256);
  let arenaSize = 256;
  let used = 0;

  // UTF-8 of s at the arena's next free byte: [offset in the arena,
  // length]. ASCII is copied directly; anything else through TextEncoder.
  function putUtf8(s, fn, argument) {
    const need = used + 3 * s.length;
    if (need > arenaSize) {
      const size = Math.max(need, 2 * arenaSize);
      arena = x._rl_textArena(size);
      if (!arena) throw rotlabError('TEXT_TOO_LONG', { function: fn, argument, length: s.length, max: MAX_TEXT });
      arenaSize = size;
    }
    const u8 = core.HEAPU8;
    const start = arena + used;
    let i = 0;
    for (; i < s.length; i++) {
      const c = s.charCodeAt(i);
      if (c >= 128) break;
      u8[start + i] = c;
    }
    let length = i;
    if (i < s.length) length = i + encoder.encodeInto(s.slice(i), u8.subarray(start + i, arena + arenaSize)).written;
    const offset = used;
    used += length;
    return [offset, length];
  }

  function string(fn, argument, v) {
    if (typeof v !== 'string') throw wrongType(fn, argument, 'string', v);
    if (v.length > MAX_TEXT) throw rotlabError('TEXT_TOO_LONG', { function: fn, argument, length: v.length, max: MAX_TEXT });
    // A lone surrogate has no UTF-8 form; the conversion would merge it with
    // the next character and shift every column in a parser message.
    if (!v.isWellFormed()) throw rotlabError('BROKEN_TEXT', { function: fn, argument });
    return v;
  }

  // The memory as doubles, and io alone (io[0] is f[B]); a view is
  // replaced (it reads as length 0) when the module's memory grows, which
  // a call or the text arena can make it do.
  let f = core.HEAPF64;
  let io = f.subarray(B, B + IO_SIZE);
  const view = () => {
    if (io.length === 0) {
      f = core.HEAPF64;
      io = f.subarray(B, B + IO_SIZE);
    }
    return io;
  };

  // Every writer writes its argument at io[at] and returns io as it is now
  // (after a text argument the memory may have moved).
  const w = {
    putQuat,
    putVec3,
    putMat3,
    // Before the arguments: io, and an empty text arena.
    begin() {
      used = 0;
      return view();
    },
    // After the call: io, to read the result from.
    io: view,
    num(at, fn, argument, v) {
      if (typeof v !== 'number') throw wrongType(fn, argument, 'number', v);
      io[at] = v;
      return io;
    },
    bool(at, fn, argument, v) {
      if (typeof v !== 'boolean') throw wrongType(fn, argument, 'boolean', v);
      io[at] = v ? 1 : 0;
      return io;
    },
    vec3(at, fn, argument, v) {
      if (!isList(v, 3)) throw wrongType(fn, argument, 'vector', v);
      const v0 = v[0],
        v1 = v[1],
        v2 = v[2];
      if (typeof v0 !== 'number' || typeof v1 !== 'number' || typeof v2 !== 'number') {
        const i = [v0, v1, v2].findIndex((c) => typeof c !== 'number');
        throw wrongType(fn, `${argument}[${i}]`, 'number', v[i]);
      }
      io[at] = v0;
      io[at + 1] = v1;
      io[at + 2] = v2;
      return io;
    },
    quat(at, fn, argument, q) {
      if (q === null || typeof q !== 'object' || Array.isArray(q)) throw wrongType(fn, argument, 'quaternion', q);
      const qw = q.w,
        qx = q.x,
        qy = q.y,
        qz = q.z;
      if (typeof qw !== 'number' || typeof qx !== 'number' || typeof qy !== 'number' || typeof qz !== 'number') {
        // A typed array has no w, x, y, z: it is not a quaternion at all.
        if (ArrayBuffer.isView(q)) throw wrongType(fn, argument, 'quaternion', q);
        const k = ['w', 'x', 'y', 'z'].find((c) => typeof q[c] !== 'number');
        throw wrongType(fn, `${argument}.${k}`, 'number', q[k]);
      }
      io[at] = qw;
      io[at + 1] = qx;
      io[at + 2] = qy;
      io[at + 3] = qz;
      return io;
    },
    mat3(at, fn, argument, m) {
      if (!isList(m, 3)) throw wrongType(fn, argument, 'matrix', m);
      const r0 = m[0],
        r1 = m[1],
        r2 = m[2];
      // The rows' names are made only for a message, not on every call.
      if (!isList(r0, 3) || !isList(r1, 3) || !isList(r2, 3) || !allNumbers(r0) || !allNumbers(r1) || !allNumbers(r2))
        return badMatrix(fn, argument, m);
      io[at] = r0[0];
      io[at + 1] = r0[1];
      io[at + 2] = r0[2];
      io[at + 3] = r1[0];
      io[at + 4] = r1[1];
      io[at + 5] = r1[2];
      io[at + 6] = r2[0];
      io[at + 7] = r2[1];
      io[at + 8] = r2[2];
      return io;
    },
    // A name of a list: its wire number, or -1 and the string for the core
    // to say what is wrong with it.
    choice(at, names, fn, argument, v) {
      const i = names.get(v);
      if (i !== undefined) {
        io[at] = i;
        return io;
      }
      const [p, n] = putUtf8(string(fn, argument, v), fn, argument);
      const g = view();
      g[at] = -1;
      g[at + 1] = p;
      g[at + 2] = n;
      return g;
    },
    text(at, fn, argument, v) {
      const [p, n] = putUtf8(string(fn, argument, v), fn, argument);
      const g = view();
      g[at] = p;
      g[at + 1] = n;
      return g;
    },
    // An option without a default: presence, then the value.
    optional(at, fn, argument, v) {
      if (v === undefined) {
        io[at] = 0;
        return io;
      }
      w.num(at + 1, fn, argument, v);
      io[at] = 1;
      return io;
    },
    options(fn, argument, v) {
      if (v === undefined) return {};
      if (v === null || typeof v !== 'object' || Array.isArray(v) || ArrayBuffer.isView(v)) throw wrongType(fn, argument, 'options', v);
      return v;
    },
    input: (at, fn, argument, v) => writeInput(w, at, fn, argument, v),
    // Readers of results: r is io or (in a list's items) the whole memory,
    // at an index into it.
    warnings(r, at) {
      const out = [];
      let p = at + 1;
      for (let i = 0; i < r[at]; i++) {
        const code = CODES[r[p]];
        const count = r[p + 1];
        const params = paramsOf(code, r.subarray(p + 2, p + 2 + count), []);
        out.push({ code: code.name, params, message: render(code.name, params, 'en') });
        p += 2 + count;
      }
      return out;
    },
    // parseRotation's result: analyze's input object (wire::put of a
    // RotationInput: tag, 9 numbers, sequence).
    rotationInput(r, at) {
      const kind = INPUT_KINDS[r[at]];
      const n = Array.from(r.subarray(at + 1, at + 10));
      if (kind === 'matrix') return { matrix: [n.slice(0, 3), n.slice(3, 6), n.slice(6, 9)] };
      if (kind === 'quat') return { quat: { w: n[0], x: n[1], y: n[2], z: n[3] } };
      if (kind === 'euler') return { euler: { seq: SEQ_NAMES[r[at + 10]], angles: n.slice(0, 3) } };
      if (kind === 'axisAngle') return { axisAngle: { axis: n.slice(0, 3), angle: n[3] } };
      return { rotvec: n.slice(0, 3) };
    },
    // A list's items are elsewhere in memory: read from f.
    list(address, n, stride, read) {
      const out = new Array(n);
      for (let i = 0, p = address / 8; i < n; i++, p += stride) out[i] = read(w, f, p);
      return out;
    },
    // The Error of a failed call, from the record wire::fail wrote.
    failure() {
      view();
      const code = CODES[f[B]];
      const count = f[B + 1];
      const numbers = Array.from(f.subarray(B + 2, B + 2 + count));
      const texts = [];
      const u8 = core.HEAPU8;
      for (let i = 0, p = B + 3 + count; i < f[B + 2 + count]; i++, p += 2) texts.push(decoder.decode(u8.subarray(f[p], f[p] + f[p + 1])));
      return rotlabError(code.name, paramsOf(code, numbers, texts));
    },
  };
  return { w, x, B, rotlabError, wrongType };
}

const INPUT_KINDS = ['matrix', 'quat', 'euler', 'axisAngle', 'rotvec'];

// analyze's input: {matrix} | {quat} | {euler: {seq, angles}} |
// {axisAngle: {axis, angle}} | {rotvec}, as wire::Reader::input reads it.
function writeInput(w, at, fn, argument, input) {
  if (input === null || typeof input !== 'object' || Array.isArray(input) || ArrayBuffer.isView(input))
    throw wrongType(fn, argument, 'input', input);
  const keys = Object.keys(input);
  const unknown = keys.find((k) => !INPUT_KINDS.includes(k));
  if (unknown !== undefined) throw rotlabError('INPUT_UNKNOWN_KEY', { function: fn, argument, key: unknown });
  if (keys.length !== 1) throw rotlabError('INPUT_KEY_COUNT', { function: fn, argument, count: keys.length });
  const kind = keys[0];
  const value = input[kind];
  const name = `${argument}.${kind}`;
  w.io()[at] = INPUT_KINDS.indexOf(kind);
  let seq = 'XYZ';
  if (kind === 'matrix') w.mat3(at + 1, fn, name, value);
  else if (kind === 'quat') w.quat(at + 1, fn, name, value);
  else if (kind === 'rotvec') w.vec3(at + 1, fn, name, value);
  else {
    if (value === null || typeof value !== 'object' || Array.isArray(value)) throw wrongType(fn, name, 'object', value);
    if (kind === 'euler') {
      seq = value.seq;
      w.vec3(at + 1, fn, `${name}.angles`, value.angles);
    } else {
      w.vec3(at + 1, fn, `${name}.axis`, value.axis);
      w.num(at + 4, fn, `${name}.angle`, value.angle);
    }
  }
  return w.choice(at + 10, SEQUENCE_INDEX(), fn, `${name}.seq`, seq);
}
let sequenceIndex = null;
function SEQUENCE_INDEX() {
  if (!sequenceIndex) {
    const { SEQUENCES } = require('./wire.gen.cjs');
    sequenceIndex = new Map(SEQUENCES.map((s, i) => [s, i]));
  }
  return sequenceIndex;
}

module.exports = { makeWire, rotlabError, wrongType };
