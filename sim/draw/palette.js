'use strict';
// Arena colours as the drawing shows them. Names are the language's palette; the nominal RGB of
// each is the default robot profile's colour table (what the sensor reads on that colour), so the
// picture and the simulated sensor agree. A child's own calibration does not repaint the arena.
const { DEFAULT_PROFILE } = require('../profile');

const SPELLINGS = Object.freeze({ gray: 'grey' });
const HEX = /^#([0-9a-f]{6})$/i;

/** [r, g, b] for a palette name (any case, `gray` or `grey`) or a "#rrggbb" string. */
function colourToRgb(colour) {
  if (Array.isArray(colour) && colour.length === 3) return colour.map(Number);
  if (colour && typeof colour === 'object' && 'r' in colour) return [colour.r, colour.g, colour.b];
  const text = String(colour).trim().toLowerCase();
  const hex = HEX.exec(text);
  if (hex) {
    const value = parseInt(hex[1], 16);
    return [(value >> 16) & 255, (value >> 8) & 255, value & 255];
  }
  const rgb = DEFAULT_PROFILE.colourTable[SPELLINGS[text] || text];
  if (!rgb) {
    const names = Object.keys(DEFAULT_PROFILE.colourTable).join(', ');
    throw new Error(`unknown colour ${JSON.stringify(colour)}: expected "#rrggbb" or one of ${names}`);
  }
  return rgb.slice();
}

/** A CSS colour string a Canvas2D context accepts. */
function cssColour(colour, alpha = 1) {
  const [r, g, b] = colourToRgb(colour).map((c) => Math.round(Math.min(255, Math.max(0, c))));
  return alpha >= 1 ? `rgb(${r}, ${g}, ${b})` : `rgba(${r}, ${g}, ${b}, ${alpha})`;
}

/** The colour mixed towards black (amount > 0) or white (amount < 0), for outlines and shading. */
function shade(colour, amount) {
  const target = amount > 0 ? 0 : 255;
  const weight = Math.abs(amount);
  return colourToRgb(colour).map((c) => Math.round(c + (target - c) * weight));
}

module.exports = { colourToRgb, cssColour, shade };
