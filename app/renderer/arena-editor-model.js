'use strict';
// The arena editor's document: a continuous arena being edited, with grid snap and undo.
// Pure (no DOM): the dialog in arena-editor.js turns pointer gestures into these operations.
// Every operation is one undo step; a drag is one step however far it moves.

const SHAPE_LAYERS = ['obstacles', 'walls', 'regions']; // hit-test order: what is drawn on top first

const copy = (value) => JSON.parse(JSON.stringify(value));

function normalisedRect(from, to) {
  return { x: Math.min(from.x, to.x), y: Math.min(from.y, to.y), w: Math.abs(to.x - from.x), h: Math.abs(to.y - from.y) };
}

function insidePolygon(points, x, y) {
  let inside = false;
  for (let i = 0, j = points.length - 1; i < points.length; j = i++) {
    const [xi, yi] = points[i];
    const [xj, yj] = points[j];
    if ((yi > y) !== (yj > y) && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

function contains(shape, { x, y }) {
  if (shape.shape === 'polygon') return insidePolygon(shape.points, x, y);
  return x >= shape.x && x <= shape.x + shape.w && y >= shape.y && y <= shape.y + shape.h;
}

function translated(shape, dx, dy) {
  if (shape.shape === 'polygon') return { ...shape, points: shape.points.map(([px, py]) => [px + dx, py + dy]) };
  return { ...shape, x: shape.x + dx, y: shape.y + dy };
}

/**
 * @param {object} arena  a validated continuous arena (it is copied, never changed)
 * @param {{validate: (doc, fileName) => object}} deps  sim's validateArena
 */
function createArenaEditorModel(arena, { validate }) {
  if (arena.kind !== 'continuous') throw new Error('only continuous arenas can be edited here');
  let doc = copy(arena);
  for (const layer of SHAPE_LAYERS) doc[layer] = doc[layer] || [];
  const past = [];
  const future = [];
  let drag = null; // {ref, origin} while a shape or the start is being dragged

  const grid = () => doc.cellSize;
  const snap = (v) => Math.round(v / grid()) * grid();
  const clampX = (v) => Math.max(0, Math.min(doc.width, v));
  const clampY = (v) => Math.max(0, Math.min(doc.height, v));
  const snapPoint = (p) => ({ x: clampX(snap(p.x)), y: clampY(snap(p.y)) });

  function commit(change) {
    past.push(copy(doc));
    future.length = 0;
    change();
  }

  function shapeAt(ref) {
    if (ref.layer === 'goal') return doc.goal;
    if (ref.layer === 'start') return null;
    return doc[ref.layer][ref.index];
  }

  const api = {
    get arena() { return doc; },
    get canUndo() { return past.length > 0; },
    get canRedo() { return future.length > 0; },
    snapPoint,

    /**
     * Adds a rectangle dragged from one corner to the other (snapped); a zero-size one is ignored.
     * A wall dragged along a straight line is a thin wall, one grid cell thick.
     */
    addRect(layer, from, to, colour) {
      const rect = normalisedRect(snapPoint(from), snapPoint(to));
      if (layer === 'walls' && (rect.w === 0) !== (rect.h === 0)) {
        const across = rect.w === 0 ? ['x', 'w', doc.width] : ['y', 'h', doc.height];
        const [at, size, limit] = across;
        rect[size] = Math.min(grid(), limit);
        rect[at] = Math.min(rect[at], limit - rect[size]); // a line on the far edge grows inwards
      }
      if (rect.w === 0 || rect.h === 0) return null;
      const shape = { shape: 'rect', ...rect, ...(colour ? { colour } : {}) };
      commit(() => {
        if (layer === 'goal') doc.goal = { ...shape, colour: colour || 'yellow' };
        else doc[layer].push(shape);
      });
      return layer === 'goal' ? { layer: 'goal' } : { layer, index: doc[layer].length - 1 };
    },

    /** Puts the (first) start pose at a point, keeping its heading. */
    setStart(point) {
      const p = snapPoint(point);
      commit(() => {
        doc.start = [{ ...doc.start[0], x: p.x, y: p.y }, ...doc.start.slice(1)];
      });
    },

    /** Turns the start by 90° to the left (headings count anticlockwise). */
    turnStart() {
      commit(() => {
        doc.start = [{ ...doc.start[0], heading: ((doc.start[0].heading || 0) + 90) % 360 }, ...doc.start.slice(1)];
      });
    },

    /** What is under a point: the start, then the topmost obstacle, wall, goal or floor region. */
    hitTest(point) {
      const start = doc.start[0];
      if (Math.hypot(point.x - start.x, point.y - start.y) <= grid()) return { layer: 'start' };
      for (const layer of SHAPE_LAYERS.slice(0, 2)) {
        for (let i = doc[layer].length - 1; i >= 0; i--) if (contains(doc[layer][i], point)) return { layer, index: i };
      }
      if (doc.goal && contains(doc.goal, point)) return { layer: 'goal' };
      for (let i = doc.regions.length - 1; i >= 0; i--) if (contains(doc.regions[i], point)) return { layer: 'regions', index: i };
      return null;
    },

    beginDrag(ref) {
      past.push(copy(doc));
      future.length = 0;
      drag = { ref, origin: copy(doc) };
    },
    /** Moves the dragged thing by (dx, dy) from where the drag began, in whole grid cells. */
    dragBy(dx, dy) {
      if (!drag) return;
      const sx = snap(dx);
      const sy = snap(dy);
      doc = copy(drag.origin);
      if (drag.ref.layer === 'start') {
        const s = doc.start[0];
        doc.start[0] = { ...s, x: clampX(s.x + sx), y: clampY(s.y + sy) };
      } else if (drag.ref.layer === 'goal') {
        doc.goal = translated(doc.goal, sx, sy);
      } else {
        doc[drag.ref.layer][drag.ref.index] = translated(shapeAt(drag.ref), sx, sy);
      }
    },
    endDrag() {
      if (!drag) return;
      // A click without movement is not an edit.
      if (JSON.stringify(drag.origin) === JSON.stringify(doc)) past.pop();
      drag = null;
    },

    remove(ref) {
      if (!ref || ref.layer === 'start') return;
      commit(() => {
        if (ref.layer === 'goal') doc.goal = null;
        else doc[ref.layer].splice(ref.index, 1);
      });
    },

    setNames({ name, title }) {
      commit(() => {
        doc.name = name;
        doc.title = title;
      });
    },

    undo() {
      if (!past.length) return;
      future.push(copy(doc));
      doc = past.pop();
    },
    redo() {
      if (!future.length) return;
      past.push(copy(doc));
      doc = future.pop();
    },

    /** The edited arena, validated as any arena file is (an ArenaError names the field). */
    result() {
      return validate(copy(doc), `${doc.name}.json`);
    },
  };
  return api;
}

module.exports = { createArenaEditorModel };
