'use strict';
// The JavaScript face of the contract (../shared/api.md, v1.2) over the wasm
// core: the functions generated from wire/schema.cjs (js/wire.gen.cjs) on
// the wire of js/wire.cjs, rl.playground beside them, and rl.batch.

const { makeBatch } = require('./batch.cjs');
const { makeWire } = require('./wire.cjs');
const { bindFunctions, bindPlayground } = require('./wire.gen.cjs');

function makeApi(core) {
  const { w, x, rotlabError, wrongType } = makeWire(core);
  const api = bindFunctions(w, x);
  api.playground = Object.freeze(bindPlayground(w, x));
  api.batch = makeBatch(core, { calls: x, w, io: 0, failure: () => w.failure(), rotlabError, wrongType });
  return Object.freeze(api);
}

module.exports = { makeApi };
