'use strict';
// What the colour sensor makes of a patch of floor: the RGB it reads (the profile's calibration
// table gives the reading for each named arena colour; "#rrggbb" colours read as themselves) and
// how that reading is classified. A target colour matches, by the profile's colourMatching:
// 'rgb' (chapter 3) when every channel is within colourToleranceRgb of the table's entry;
// 'netlogo' (listing 5.8) when the reading's NetLogo colour number (approximate-rgb) is less than
// colourNumberThreshold from the target's number (55 for green or `colour-ahead? 55`; 52 for 52).
// The reported name is, in both modes, the nearest table entry within the RGB tolerance.
const { canonicalColourName, colourNameOfNumber, NETLOGO_NUMBERS } = require('../lang/colours');
const { approximateRgbTenths, wrapColourNumber } = require('../lang/approximate-rgb');

const { abs } = Math; // not a global lookup: every reading calls it (docs/nxt.md, "Test speed")

const HEX = /^#([0-9a-f]{6})$/i;

/** The RGB the sensor reads on an arena colour (a palette name or "#rrggbb"). */
function readingOf(colour, profile) {
  const hex = HEX.exec(colour);
  if (hex) {
    const value = parseInt(hex[1], 16);
    return [(value >> 16) & 255, (value >> 8) & 255, value & 255];
  }
  const rgb = profile.colourTable[canonicalColourName(colour) || colour];
  if (!rgb) throw new Error(`the robot profile's colour table has no entry for ${JSON.stringify(colour)}`);
  return [rgb[0], rgb[1], rgb[2]];
}

/** A colour name for `colour-ahead?`'s argument: a name, or a NetLogo number (55 = green; 52 = a green shade). */
function targetName(arg) {
  if (typeof arg === 'string') return canonicalColourName(arg.toLowerCase());
  return typeof arg === 'number' && Number.isFinite(arg) ? colourNameOfNumber(arg) : null;
}

function createColourClassifier(profile) {
  const names = Object.keys(profile.colourTable);
  const table = names.map((name) => profile.colourTable[name]);
  const tolerance = profile.colourToleranceRgb;

  function withinTolerance(rgb, entry) {
    return abs(rgb[0] - entry[0]) <= tolerance && abs(rgb[1] - entry[1]) <= tolerance
      && abs(rgb[2] - entry[2]) <= tolerance;
  }

  /** The nearest table colour within tolerance, or 'unknown'. */
  function classify(rgb) {
    let best = 'unknown';
    let bestDistance = Infinity;
    table.forEach((entry, i) => {
      if (!withinTolerance(rgb, entry)) return;
      const d = (rgb[0] - entry[0]) ** 2 + (rgb[1] - entry[1]) ** 2 + (rgb[2] - entry[2]) ** 2;
      if (d < bestDistance) { best = names[i]; bestDistance = d; }
    });
    return best;
  }

  /** Whether a reading matches the target colour (a name or NetLogo number). */
  function matchesRgb(rgb, target) {
    const entry = profile.colourTable[targetName(target)];
    return entry !== undefined && withinTolerance(rgb, entry);
  }

  const thresholdTenths = profile.colourNumberThreshold * 10;
  /** Listing 5.8: abs(approximate-rgb r g b − target) < threshold, in NetLogo's tenths. */
  function matchesNumber(rgb, target) {
    const number = targetNumber(target);
    return number !== null && abs(approximateRgbTenths(rgb[0], rgb[1], rgb[2]) - number * 10) < thresholdTenths;
  }

  return { classify, matches: profile.colourMatching === 'netlogo' ? matchesNumber : matchesRgb, names };
}

/** The NetLogo colour number listing 5.8 compares with: a name's base number, a number itself (wrapped). */
function targetNumber(arg) {
  if (typeof arg === 'number') return Number.isFinite(arg) ? wrapColourNumber(arg) : null;
  const name = targetName(arg);
  return name === null ? null : NETLOGO_NUMBERS[name];
}

module.exports = { readingOf, targetName, targetNumber, createColourClassifier };
