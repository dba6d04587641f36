'use strict';
// Electron serves the renderer from its own app://evobot/ origin instead of file:// (which would
// give the page every local file as its origin): what a request for that origin answers, and
// which URLs are the app's own (every other navigation, redirect or request is refused). No
// electron here, so it is tested in Node; app/main.js only wires it in.
const fs = require('fs');
const { staticFileFor, typeOf } = require('./web/static-files');
const { CSP } = require('./csp');

const SCHEME = 'app';
const ORIGIN = `${SCHEME}://evobot`;
const INDEX_URL = `${ORIGIN}/index.html`;

const HEADERS = { 'Content-Security-Policy': CSP, 'X-Content-Type-Options': 'nosniff', 'Cache-Control': 'no-cache' };

/** Whether a URL is one of the app's own pages or files. */
function isOwnUrl(url) {
  try {
    const u = new URL(url);
    return u.protocol === `${SCHEME}:` && u.host === 'evobot';
  } catch {
    return false;
  }
}

/**
 * The answer to a request for an app:// URL: {status, headers, body} (body a Buffer or text).
 * @param {string} url
 * @param {string} root the renderer folder
 */
function appResponse(url, root) {
  const file = isOwnUrl(url) ? staticFileFor(root, new URL(url).pathname) : null;
  if (!file) return { status: 404, headers: { ...HEADERS, 'Content-Type': 'text/plain; charset=utf-8' }, body: 'Not found\n' };
  return { status: 200, headers: { ...HEADERS, 'Content-Type': typeOf(file) }, body: fs.readFileSync(file) };
}

/** Requests the app may make: its own files, and blob:/data: URLs it made itself. */
const isAllowedRequest = (url) => isOwnUrl(url) || /^(blob|data|devtools):/.test(url);

module.exports = { SCHEME, ORIGIN, INDEX_URL, appResponse, isOwnUrl, isAllowedRequest };
