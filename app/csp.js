'use strict';
// The renderer's Content Security Policy, one string for both shells: the web host sends it as a
// header, Electron's app:// protocol with every response. No inline scripts or styles: Blockly's
// own <style> elements become <link>s to blobs of their text (app/renderer/styles-as-links.js);
// element.style (CSSOM) is not inline style either.
// frame-ancestors works only in a header, so no page may frame the app (clickjacking).
const CSP = [
  "default-src 'self'",
  "script-src 'self'",
  "style-src 'self' blob:",
  "img-src 'self' data: blob:",
  "connect-src 'self'",
  "worker-src 'self'",
  "object-src 'none'",
  "base-uri 'none'",
  "form-action 'none'",
  "frame-ancestors 'none'",
].join('; ');

module.exports = { CSP };
