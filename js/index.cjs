'use strict';
// Node entry: const { loadRotLab } = require('rotlab').
const path = require('path');
const { makeApi } = require('./api.cjs');

let loading = null;

function loadRotLab() {
  if (!loading) {
    const file = path.join(__dirname, '..', 'build', 'wasm', 'rotlab_core.js');
    let createRotLabCore;
    try {
      createRotLabCore = require(file);
    } catch (e) {
      return Promise.reject(new Error(`rotlab: the wasm module is not built (${file}); run npm run build`));
    }
    loading = createRotLabCore().then(makeApi);
    loading.catch(() => {
      loading = null;
    });
  }
  return loading;
}

module.exports = { loadRotLab };
