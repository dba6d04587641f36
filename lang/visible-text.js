'use strict';
// Text from a file or a message, made safe to show: control characters, bidi overrides,
// invisible joiners and lone surrogates become `U+XXXX`, so a message never carries raw bytes
// (a terminal escape, a right-to-left override) from the input it complains about. Pure.

// C0 and C1 controls, DEL, bidi marks and overrides, zero-width and invisible formatting, BOM,
// interlinear annotations, and surrogate halves (a valid pair is matched first and kept).
// eslint-disable-next-line no-control-regex -- finding control characters is the point
const HIDDEN = /[\ud800-\udbff][\udc00-\udfff]|[\u0000-\u001f\u007f-\u009f\u00ad\u061c\u180e\u200b-\u200f\u2028-\u202e\u2060-\u206f\ufeff\ufff9-\ufffb\ud800-\udfff]/g;

const codePoint = (ch) => `U+${ch.charCodeAt(0).toString(16).toUpperCase().padStart(4, '0')}`;

/** @param {string} text @returns {string} the text with every hidden character written as U+XXXX */
function visible(text) {
  return String(text).replace(HIDDEN, (ch) => (ch.length === 2 ? ch : codePoint(ch)));
}

/** Whether the text holds a character `visible` would rewrite (names must not). */
function hasHidden(text) {
  HIDDEN.lastIndex = 0;
  for (const m of String(text).matchAll(HIDDEN)) if (m[0].length === 1) return true;
  return false;
}

module.exports = { visible, hasHidden };
