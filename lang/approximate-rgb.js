'use strict';
// NetLogo's `approximate-rgb`: the NetLogo colour number (0 .. 139.9, in tenths) nearest to an
// RGB reading, which listing 5.8 compares with a target colour number. The simulator, the
// tethered robot and the generated NXC (its table is PALETTE) all use this one definition, so
// the three agree on every reading.
//
// NetLogo's colour space (facts of NetLogo 5/6, org.nlogo.api.Color): 14 hues of 100 tenths each,
// the base colour at shade 5.0; below it every channel is scaled towards black, above it towards
// white, by step = (shade·10 − 50) / 50.48 + 0.012, truncated to whole values; 0 is pure black
// and 9.9 pure white. No two of the 1400 shades share an RGB, so a reading equal to one gets its
// number; any other reading the nearest shade by NetLogo's weighted distance (the "redmean"
// metric, with NetLogo's integer arithmetic), the lowest number on a tie.

const BASE_RGB = [
  [140, 140, 140], [215, 48, 39], [241, 105, 19], [156, 109, 70], [237, 237, 47], [87, 176, 58],
  [42, 209, 57], [27, 158, 119], [82, 196, 196], [43, 140, 190], [50, 92, 168], [123, 78, 163],
  [166, 25, 105], [224, 126, 149],
]; // gray 5, red 15, orange 25, … pink 135
const TENTHS = 1400;

function shadeOf(tenths) {
  if (tenths === 0) return [0, 0, 0];
  if (tenths === 99) return [255, 255, 255];
  const step = ((tenths % 100) - 50) / 50.48 + 0.012;
  return BASE_RGB[Math.floor(tenths / 100)].map((c) => {
    if (step < 0) return c + Math.trunc(c * step);
    if (step > 0) return c + Math.trunc((255 - c) * step);
    return c;
  });
}

/** The palette, indexed by colour number in tenths: {r, g, b: Uint8Array(1400)} (all 1400 RGBs differ). */
const PALETTE = (() => {
  const palette = { r: new Uint8Array(TENTHS), g: new Uint8Array(TENTHS), b: new Uint8Array(TENTHS) };
  for (let t = 0; t < TENTHS; t += 1) [palette.r[t], palette.g[t], palette.b[t]] = shadeOf(t);
  return Object.freeze(palette);
})();

/** NetLogo's colour distance between a reading (r1, g1, b1) and a palette colour (r2, g2, b2). */
function netlogoDistance(r1, g1, b1, r2, g2, b2) {
  const rmean = r1 + (r2 >> 1); // NetLogo's own precedence: r1 + r2 / 2
  const rd = r1 - r2;
  const gd = g1 - g2;
  const bd = b1 - b2;
  return (((512 + rmean) * rd * rd) >> 8) + 4 * gd * gd + (((767 - rmean) * bd * bd) >> 8);
}

const cache = new Map();

/** The NetLogo colour number of a reading, in tenths (0 .. 1399): `approximate-rgb r g b` × 10. */
function approximateRgbTenths(r, g, b) {
  const key = (r << 16) | (g << 8) | b;
  let found = cache.get(key);
  if (found !== undefined) return found;
  let best = Infinity;
  for (let t = 0; t < TENTHS; t += 1) {
    const d = netlogoDistance(r, g, b, PALETTE.r[t], PALETTE.g[t], PALETTE.b[t]);
    if (d < best) {
      best = d;
      found = t;
      if (d === 0) break; // the palette's RGBs are distinct: an exact match is the only one
    }
  }
  if (cache.size > 4096) cache.clear(); // noisy readings: keep the cache bounded
  cache.set(key, found);
  return found;
}

/** `approximate-rgb r g b`: the NetLogo colour number of a reading (the `colour-number` reporter). */
function approximateRgb(r, g, b) {
  return approximateRgbTenths(r, g, b) / 10;
}

/** A colour number wrapped into NetLogo's range [0, 140). */
function wrapColourNumber(n) {
  return n >= 0 && n < 140 ? n : ((n % 140) + 140) % 140;
}

module.exports = { PALETTE, TENTHS, approximateRgb, approximateRgbTenths, netlogoDistance, wrapColourNumber, shadeOf };
