'use strict';
// A static server for a built site on 127.0.0.1 (PORT, default 8080), with
// the site's Content-Security-Policy.
//   node scripts/serve.cjs [dir] [--prefix /course/rotlab/]
// With a prefix the site is served only under that path, as on a course
// server, to check that it works from a sub-path.
const http = require('http');
const fs = require('fs');
const path = require('path');

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.map': 'application/json',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
  '.json': 'application/json',
};

const CSP = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'; img-src 'self' data:";

// '/course/rotlab' → '/course/rotlab/'
function normalizePrefix(prefix) {
  const p = `/${String(prefix || '').replace(/^\/+|\/+$/g, '')}/`;
  return p === '//' ? '/' : p;
}

function serve(dir, port, host = '127.0.0.1', { prefix = '/' } = {}) {
  const root = path.resolve(dir);
  const base = normalizePrefix(prefix);
  const server = http.createServer((req, res) => {
    let file;
    let pathname;
    try {
      pathname = decodeURIComponent(new URL(req.url, 'http://localhost').pathname);
    } catch {
      res.writeHead(400).end('bad request');
      return;
    }
    if (pathname === base.slice(0, -1)) {
      res.writeHead(301, { location: base }).end();
      return;
    }
    if (!pathname.startsWith(base)) {
      res.writeHead(404, { 'content-type': 'text/plain' }).end('not found');
      return;
    }
    file = path.join(root, pathname.slice(base.length));
    if (file !== root && !file.startsWith(root + path.sep)) {
      res.writeHead(403).end('forbidden');
      return;
    }
    if (fs.existsSync(file) && fs.statSync(file).isDirectory()) file = path.join(file, 'index.html');
    fs.readFile(file, (err, data) => {
      if (err) {
        res.writeHead(404, { 'content-type': 'text/plain' }).end('not found');
        return;
      }
      res.writeHead(200, {
        'content-type': TYPES[path.extname(file)] || 'application/octet-stream',
        'cache-control': 'no-cache',
        'content-security-policy': CSP,
        // Course pages on other origins load rotlab.js and the .wasm with CORS.
        'access-control-allow-origin': '*',
      });
      res.end(data);
    });
  });
  return new Promise((resolve) => server.listen(port, host, () => resolve(server)));
}

module.exports = { serve, CSP };

if (require.main === module) {
  const args = process.argv.slice(2);
  const at = args.indexOf('--prefix');
  const prefix = at >= 0 ? args.splice(at, 2)[1] : process.env.PREFIX || '/';
  const port = Number(process.env.PORT || 8080);
  const dir = args[0] || path.join(__dirname, '..', 'build', 'site');
  serve(dir, port, '127.0.0.1', { prefix }).then((s) =>
    console.log(`RotLab playground: http://127.0.0.1:${s.address().port}${normalizePrefix(prefix)}`),
  );
}
