'use strict';
// Colour names and NetLogo colour numbers, the one table the language, blocks, simulator and
// robot share. The thesis's grammars name colours by NetLogo number (`colour-ahead? 55`),
// children by name (`colour-ahead? green`); both mean the same colour.
const { wrapColourNumber } = require('./approximate-rgb');

// NetLogo base colours in hue order: each hue owns the band [10k, 10k+10) with its base at 10k+5;
// band 0 runs black (0) .. grey (5) .. white (9.9).
const NETLOGO_NUMBERS = Object.freeze({
  black: 0, grey: 5, white: 9.9, red: 15, orange: 25, brown: 35, yellow: 45, green: 55,
  lime: 65, turquoise: 75, cyan: 85, sky: 95, blue: 105, violet: 115, magenta: 125, pink: 135,
});
const COLOUR_NAMES = Object.freeze(Object.keys(NETLOGO_NUMBERS));
const BASE_NUMBERS = new Set(Object.values(NETLOGO_NUMBERS));
const HUE_BANDS = COLOUR_NAMES.slice(3); // red .. pink, band 1 .. 13

// American spellings accepted anywhere a colour word is ("color-ahead-gray?").
const SPELLINGS = [[/color/g, 'colour'], [/gray/g, 'grey']];

/** The British spelling the language uses for `word` (color → colour, gray → grey). */
function britishSpelling(word) {
  let out = word;
  for (const [pattern, replacement] of SPELLINGS) out = out.replace(pattern, replacement);
  return out;
}

/** The canonical colour name for a (lower-case) word, or null if it names no colour. */
function canonicalColourName(word) {
  const name = britishSpelling(word);
  return Object.prototype.hasOwnProperty.call(NETLOGO_NUMBERS, name) ? name : null;
}

/** NetLogo number of a canonical colour name. */
function colourNumber(name) {
  return NETLOGO_NUMBERS[name];
}

/**
 * The colour name a NetLogo number falls in: its hue band (57 is a light green → green);
 * in band 0 the nearest of black 0, grey 5, white 9.9. Numbers wrap at 140 as in NetLogo.
 */
function colourNameOfNumber(n) {
  const wrapped = wrapColourNumber(n);
  const band = Math.floor(wrapped / 10);
  if (band > 0) return HUE_BANDS[band - 1];
  if (wrapped < 2.5) return 'black';
  return wrapped < 7.45 ? 'grey' : 'white';
}

/**
 * A NetLogo number as a child would say it: the colour it falls in and how much darker (-) or
 * lighter (+) than that colour's base it is, in steps of -2 … 2 (57 is a light green: green, +1;
 * 52 a dark green, -1; 55 green itself, 0). Band 0 reads black, dark grey … light grey, white.
 */
function colourShade(n) {
  const wrapped = wrapColourNumber(n);
  if (wrapped < 10) {
    if (wrapped < 1) return { name: 'black', tone: 0 };
    if (wrapped >= 9) return { name: 'white', tone: 0 };
    return { name: 'grey', tone: wrapped < 4 ? -1 : wrapped < 6 ? 0 : 1 };
  }
  const offset = (wrapped % 10) - 5;
  const tone = offset <= -3.5 ? -2 : offset <= -1.5 ? -1 : offset < 1.5 ? 0 : offset < 3.5 ? 1 : 2;
  return { name: colourNameOfNumber(wrapped), tone };
}

/**
 * Whether an RGB reading matches the calibrated RGB of colour `name` within `tolerance` on every
 * channel (the ±tolerance rule of the thesis, chapter 3). `colourTable` maps name → [r, g, b].
 */
function colourMatches(rgb, name, colourTable, tolerance) {
  const target = colourTable[name];
  if (!target) return false;
  return Math.abs(rgb.r - target[0]) <= tolerance
    && Math.abs(rgb.g - target[1]) <= tolerance
    && Math.abs(rgb.b - target[2]) <= tolerance;
}

/** The calibrated colour nearest (Euclidean RGB) to a reading. */
function nearestColourName(rgb, colourTable) {
  let best = null;
  let bestDistance = Infinity;
  for (const name of Object.keys(colourTable)) {
    const [r, g, b] = colourTable[name];
    const d = (rgb.r - r) ** 2 + (rgb.g - g) ** 2 + (rgb.b - b) ** 2;
    if (d < bestDistance) {
      bestDistance = d;
      best = name;
    }
  }
  return best;
}

/**
 * A copy of a program (or any AST node) in which every `colour-ahead?` with a base colour's
 * NetLogo number says the colour by name (`colour-ahead? 55` → `colour-ahead? green`, as the
 * thesis's grammars write them): the same target under either colour-matching rule (a shade
 * such as 52 stays a number: by listing 5.8 it is not green, and is marked `shade: true`, so the
 * blocks show it as a swatch and words, "dark green", and keep its number). For children, who read names.
 */
function nameColourNumbers(node) {
  if (Array.isArray(node)) return node.map(nameColourNumbers);
  if (!node || typeof node !== 'object') return node;
  const copy = Object.fromEntries(Object.entries(node).map(([key, value]) => [key, key === 'loc' ? value : nameColourNumbers(value)]));
  if (copy.type === 'Sensor' && copy.name === 'colour-ahead?' && copy.arg && copy.arg.type === 'Number') {
    const { value, ...rest } = copy.arg;
    copy.arg = BASE_NUMBERS.has(value) ? { ...rest, type: 'Colour', name: colourNameOfNumber(value) } : { ...copy.arg, shade: true };
  }
  return copy;
}

module.exports = {
  NETLOGO_NUMBERS, COLOUR_NAMES, britishSpelling, canonicalColourName, colourNumber,
  colourNameOfNumber, colourShade, colourMatches, nearestColourName, nameColourNumbers,
};
