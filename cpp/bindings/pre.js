// Node 20 has a global fetch, and Emscripten 3.1.6 then tries to fetch the
// .wasm by file path ("Failed to parse URL"). In Node, hide fetch so that the
// module reads the file instead.
if (typeof process === 'object' && process.versions && process.versions.node) {
  var fetch = undefined;
}
