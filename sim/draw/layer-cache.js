'use strict';
// The parts of a scene that stay the same from one replay frame to the next (the floor, the walls),
// painted once into canvases of their own and copied onto the picture each frame. Canvases come from
// the caller (`makeCanvas(width, height)`: a browser canvas, an OffscreenCanvas), so this file, like
// the rest of sim/draw, touches no DOM.

const sameKey = (a, b) => a.length === b.length && a.every((part, i) => part === b[i]);

/** @param {(width: number, height: number) => {width, height, getContext}} makeCanvas */
function createLayerCache(makeCanvas) {
  const layers = new Map(); // name → {key, canvas}

  return {
    /**
     * Copies layer `name` onto ctx (canvas pixels, 0,0), painting it first with `paint(layerCtx)` when
     * its `key` (a list compared part by part) or the picture's size changed.
     */
    draw(ctx, name, key, paint) {
      const { width, height } = ctx.canvas;
      let layer = layers.get(name);
      if (!layer || layer.canvas.width !== width || layer.canvas.height !== height) {
        layer = { key: null, canvas: makeCanvas(width, height) };
        layers.set(name, layer);
      }
      if (!layer.key || !sameKey(layer.key, key)) {
        const layerCtx = layer.canvas.getContext('2d');
        layerCtx.setTransform(1, 0, 0, 1, 0, 0);
        layerCtx.clearRect(0, 0, width, height);
        paint(layerCtx);
        layer.key = key;
      }
      ctx.save();
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.drawImage(layer.canvas, 0, 0);
      ctx.restore();
    },
  };
}

module.exports = { createLayerCache };
