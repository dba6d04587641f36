'use strict';
const { heatmapColour, countToUnit, CIVIDIS } = require('../../sim/draw/colour-map');

// CIE L* of an sRGB colour: the lightness people perceive.
const lightness = (rgb) => {
  const [r, g, b] = rgb.map((c) => {
    const s = c / 255;
    return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
  });
  const y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  return y > 216 / 24389 ? 116 * Math.cbrt(y) - 16 : (24389 / 27) * y;
};

describe('heatmapColour', () => {
  test('ends on the published cividis end points, grey in the middle', () => {
    expect(heatmapColour(0)).toEqual([0, 34, 78]);
    expect(heatmapColour(1)).toEqual([254, 232, 56]);
    expect(heatmapColour(0.5)).toEqual([124, 123, 120]);
  });

  test('interpolates between control points', () => {
    const [r, g, b] = heatmapColour(0.05);
    expect(r).toBe(Math.round((0 + 10) / 2));
    expect(g).toBe(Math.round((34 + 52) / 2));
    expect(b).toBe(Math.round((78 + 112) / 2));
  });

  test('has no green: green never dominates both red and blue by much', () => {
    for (let i = 0; i <= 100; i += 1) {
      const [r, g, b] = heatmapColour(i / 100);
      expect(g - Math.max(r, b)).toBeLessThan(25);
    }
  });

  test('lightness rises strictly along the scale (perceptually ordered)', () => {
    const samples = Array.from({ length: 101 }, (_, i) => lightness(heatmapColour(i / 100)));
    for (let i = 1; i < samples.length; i += 1) expect(samples[i]).toBeGreaterThan(samples[i - 1]);
    expect(samples[100] - samples[0]).toBeGreaterThan(60);
  });

  test('clamps out-of-range and non-numbers', () => {
    expect(heatmapColour(-3)).toEqual(CIVIDIS[0]);
    expect(heatmapColour(7)).toEqual(CIVIDIS[CIVIDIS.length - 1]);
    expect(heatmapColour(Number.NaN)).toEqual(CIVIDIS[0]);
  });
});

describe('countToUnit', () => {
  test('zero visits and an empty grid map to the bottom', () => {
    expect(countToUnit(0, 10)).toBe(0);
    expect(countToUnit(5, 0)).toBe(0);
  });

  test('the busiest cell is at the top in both scales', () => {
    expect(countToUnit(250, 250, 'log')).toBe(1);
    expect(countToUnit(250, 250, 'linear')).toBe(1);
  });

  test('log keeps a single visit visible where linear would flatten it', () => {
    expect(countToUnit(1, 500, 'linear')).toBeCloseTo(0.002, 5);
    expect(countToUnit(1, 500, 'log')).toBeCloseTo(Math.log(2) / Math.log(501), 10);
    expect(countToUnit(1, 500, 'log')).toBeGreaterThan(0.1);
  });

  test('an unknown scale is refused by name', () => {
    expect(() => countToUnit(1, 2, 'cubic')).toThrow('heatmap scale: expected one of log, linear, got "cubic"');
  });
});
