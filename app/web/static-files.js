'use strict';
// Serves the renderer folder (and nothing outside it, not even through a symlink) over HTTP.
const fs = require('fs');
const path = require('path');

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.gif': 'image/gif',
  '.cur': 'image/x-icon',
  '.mp3': 'audio/mpeg',
  '.wav': 'audio/wav',
  '.ogg': 'audio/ogg',
};

/** The file a URL path names inside root, or null when it would leave root or is hidden. */
function resolveStatic(root, urlPath) {
  let decoded;
  try {
    decoded = decodeURIComponent(urlPath.split('?')[0]);
  } catch {
    return null;
  }
  if (decoded.includes('\0')) return null;
  const relative = decoded === '/' ? 'index.html' : decoded.replace(/^\/+/, '');
  if (relative.split('/').some((part) => part.startsWith('.'))) return null;
  const file = path.resolve(root, relative);
  return file.startsWith(path.resolve(root) + path.sep) ? file : null;
}

/** The file itself when it and every link on its way stay inside root; null for a symlink out. */
function insideRoot(root, file) {
  try {
    const real = fs.realpathSync(file);
    return real.startsWith(fs.realpathSync(root) + path.sep) ? real : null;
  } catch {
    return null; // missing
  }
}

/** The real path of the regular file a URL path names inside root (symlinks out refused), or null. */
function staticFileFor(root, urlPath) {
  const named = resolveStatic(root, urlPath);
  const file = named && insideRoot(root, named);
  return file && fs.statSync(file).isFile() ? file : null;
}

/** The Content-Type of a served file. */
const typeOf = (file) => TYPES[path.extname(file)] || 'application/octet-stream';

function serveStatic(root, req, res, headers) {
  const file = staticFileFor(root, req.url);
  if (!file) {
    res.writeHead(404, { 'Content-Type': 'text/plain; charset=utf-8', ...headers });
    res.end('Not found\n');
    return;
  }
  // no-cache: the browser asks every time, and a file unchanged since (same ETag) is answered 304 and
  // not sent again; Chromium then also reuses the compiled code it cached for the bundle, so a
  // later start does not parse and compile its 2.5 MB again.
  const stat = fs.statSync(file);
  const etag = `"${stat.size.toString(36)}-${Math.floor(stat.mtimeMs).toString(36)}"`;
  const common = { 'Content-Type': typeOf(file), 'Cache-Control': 'no-cache', ETag: etag, ...headers };
  if (req.headers['if-none-match'] === etag) {
    res.writeHead(304, common);
    res.end();
    return;
  }
  res.writeHead(200, common);
  // A file removed between the check and the read ends this response, not the server.
  fs.createReadStream(file).on('error', () => res.destroy()).pipe(res);
}

module.exports = { serveStatic, resolveStatic, staticFileFor, typeOf };
