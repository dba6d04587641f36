'use strict';
const { createTransform, fitTransform, snappedRect, headingVector } = require('../../sim/draw/transform');

describe('transform', () => {
  test('worldToCanvas scales and shifts; canvasToWorld undoes it', () => {
    const t = createTransform({ scale: 4, offsetX: 10, offsetY: 20 });
    expect(t.worldToCanvas(5, 2.5)).toEqual({ x: 30, y: 30 });
    expect(t.canvasToWorld(30, 30)).toEqual({ x: 5, y: 2.5 });
    expect(t.toCanvasLength(3)).toBe(12);
  });

  test('px scales fixed sizes by the pixel ratio (1 by default)', () => {
    expect(createTransform({ scale: 1 }).px(3)).toBe(3);
    expect(createTransform({ scale: 1, pixelRatio: 2 }).px(3)).toBe(6);
    expect(fitTransform({ width: 10, height: 10 }, 100, 100, { pixelRatio: 1.5 }).px(2)).toBe(3);
  });

  test('a non-positive scale is refused', () => {
    expect(() => createTransform({ scale: 0 })).toThrow('drawing scale: expected a positive number');
  });

  test('fitTransform fits the long side and centres the short one', () => {
    const t = fitTransform({ width: 200, height: 100 }, 400, 400, { margin: 0 });
    expect(t.scale).toBe(2);
    expect(t.worldToCanvas(0, 0)).toEqual({ x: 0, y: 100 });
    expect(t.worldToCanvas(200, 100)).toEqual({ x: 400, y: 300 });
  });

  test('fitTransform honours the box position and margin', () => {
    const t = fitTransform({ width: 10, height: 10 }, 120, 120, { margin: 10, x: 100, y: 50 });
    expect(t.scale).toBe(10);
    expect(t.worldToCanvas(0, 0)).toEqual({ x: 110, y: 60 });
  });

  test('fitTransform says when the box is too small', () => {
    expect(() => fitTransform({ width: 10, height: 10 }, 20, 20, { margin: 10 })).toThrow('too small');
  });

  test('snappedRect: neighbouring boxes share an edge pixel-exactly', () => {
    const t = createTransform({ scale: 3.3 });
    const a = snappedRect(t, 0, 0, 1, 1);
    const b = snappedRect(t, 1, 0, 1, 1);
    expect(a.x + a.width).toBe(b.x);
  });

  test('headings: 0 east, 90 north (up the screen), 180 west', () => {
    const close = (v, dx, dy) => {
      expect(v.dx).toBeCloseTo(dx, 12);
      expect(v.dy).toBeCloseTo(dy, 12);
    };
    close(headingVector(0), 1, 0);
    close(headingVector(90), 0, -1);
    close(headingVector(180), -1, 0);
    close(headingVector(270), 0, 1);
  });
});
