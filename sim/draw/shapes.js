'use strict';
// Canvas paths for the arena format's shapes and a few drawing primitives the layers share.

/** Begins a path tracing a `rect` or `polygon` shape (world units) through the transform. */
function traceShape(ctx, shape, transform) {
  ctx.beginPath();
  if (shape.shape === 'rect') {
    const corner = transform.worldToCanvas(shape.x, shape.y);
    ctx.rect(corner.x, corner.y, transform.toCanvasLength(shape.w), transform.toCanvasLength(shape.h));
  } else if (shape.shape === 'polygon') {
    shape.points.forEach(([x, y], i) => {
      const point = transform.worldToCanvas(x, y);
      if (i === 0) ctx.moveTo(point.x, point.y);
      else ctx.lineTo(point.x, point.y);
    });
    ctx.closePath();
  } else {
    throw new Error(`cannot draw shape ${JSON.stringify(shape.shape)}: expected "rect" or "polygon"`);
  }
}

/** The centre of a shape's bounding box, in world units. */
function shapeCentre(shape) {
  if (shape.shape === 'rect') return { x: shape.x + shape.w / 2, y: shape.y + shape.h / 2, size: Math.min(shape.w, shape.h) };
  const xs = shape.points.map((p) => p[0]);
  const ys = shape.points.map((p) => p[1]);
  const [minX, maxX, minY, maxY] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
  return { x: (minX + maxX) / 2, y: (minY + maxY) / 2, size: Math.min(maxX - minX, maxY - minY) };
}

/** Begins a path for a rectangle with rounded corners (canvas px). */
function traceRoundedRect(ctx, x, y, width, height, radius) {
  const r = Math.min(radius, width / 2, height / 2);
  ctx.beginPath();
  ctx.moveTo(x + r, y);
  ctx.arcTo(x + width, y, x + width, y + height, r);
  ctx.arcTo(x + width, y + height, x, y + height, r);
  ctx.arcTo(x, y + height, x, y, r);
  ctx.arcTo(x, y, x + width, y, r);
  ctx.closePath();
}

/** A font string that resolves in browsers and in @napi-rs/canvas (which ships no default font). */
function fontOf(sizePx, weight = 'normal') {
  return `${weight} ${Math.round(sizePx)}px "DejaVu Sans", "Liberation Sans", Arial, sans-serif`;
}

/** Text with a light halo so it stays readable over any floor, heatmap or trail. */
function haloText(ctx, text, x, y, { sizePx, weight, colour = '#1b1b1b', align = 'left', baseline = 'alphabetic' }) {
  ctx.save();
  ctx.font = fontOf(sizePx, weight);
  ctx.textAlign = align;
  ctx.textBaseline = baseline;
  ctx.lineJoin = 'round';
  ctx.lineWidth = Math.max(2, sizePx / 4);
  ctx.strokeStyle = 'rgba(255, 255, 255, 0.9)';
  ctx.strokeText(text, x, y);
  ctx.fillStyle = colour;
  ctx.fillText(text, x, y);
  ctx.restore();
}

module.exports = { traceShape, shapeCentre, traceRoundedRect, fontOf, haloText };
