'use strict';
// Node entry: const { loadRotLab } = require('rotlab').
const fs = require('fs');
const path = require('path');
const { makeApi } = require('./api.cjs');

let loading = null;

function loadRotLab() {
  if (!loading) {
    const file = path.join(__dirname, '..', 'build', 'wasm', 'rotlab_core.js');
    let createRotLabCore, wasmBinary;
    try {
      createRotLabCore = require(file);
      // Given the bytes, the module never tries Node 20's fetch on a file
      // path (which fails in Emscripten 3.1.6).
      wasmBinary = fs.readFileSync(file.replace(/\.js$/, '.wasm'));
    } catch (e) {
      return Promise.reject(new Error(`rotlab: the wasm module is not built (${file}); run npm run build`, { cause: e }));
    }
    loading = createRotLabCore({ wasmBinary }).then(makeApi);
    loading.catch(() => {
      loading = null;
    });
  }
  return loading;
}

module.exports = { loadRotLab };
