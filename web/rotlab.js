// The browser's ES module: `import { loadRotLab } from './rotlab.js'` gives
// the same API object as in Node, with the .wasm found next to this file,
// wherever the site is served from. Built into the site as rotlab.js.
import createRotLabCore from '../build/wasm/rotlab_core.js';
import { makeApi } from '../js/api.cjs';

let loading = null;

export function loadRotLab() {
  if (!loading) {
    const base = import.meta.url;
    loading = createRotLabCore({ locateFile: (file) => new URL(file, base).href }).then(makeApi);
    // A failed load (network, a missing .wasm) may be retried.
    loading.catch(() => {
      loading = null;
    });
  }
  return loading;
}

export default loadRotLab;
