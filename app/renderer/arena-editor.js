'use strict';
// The arena editor dialog: draw walls, obstacles, floor colours and the goal by dragging on
// the arena, drag things to move them, click to place the start; everything snaps to the
// arena's grid and can be undone. The result is validated like an imported arena file.
const { drawScene } = require('../../sim/draw');
const { validateArena } = require('../../sim/arenas');
const { createArenaEditorModel } = require('./arena-editor-model');
const { colourName } = require('../../blocks/messages');

const CANVAS_SIZE = 560;
const TOOLS = ['move', 'walls', 'obstacles', 'regions', 'goal', 'start'];
const REGION_COLOURS = ['yellow', 'blue', 'green', 'red', 'orange', 'pink', 'cyan', 'violet', 'grey', 'black', 'white'];

/**
 * Opens the editor on `arena`; resolves with the edited, validated arena, or null.
 * @param {{dialogs, t, arena}} deps
 */
function editArena({ dialogs, t, arena }) {
  const model = createArenaEditorModel(arena, { validate: validateArena });
  const el = dialogs.element;
  let tool = 'walls';
  let selected = null;
  let gesture = null; // {kind:'draw'|'drag', from}
  let preview = null;
  let transform = null;

  // The canvas takes the arena's proportions, at most CANVAS_SIZE px on its longer side.
  const fit = CANVAS_SIZE / Math.max(arena.width, arena.height);
  const canvas = el('canvas', {
    width: String(Math.round(arena.width * fit)), height: String(Math.round(arena.height * fit)),
    class: 'editor-canvas', tabindex: '0', 'aria-label': t('editorCanvas'),
  });
  // Named as the colour blocks name them, in the page's language (the dialog is modal: no switch while open).
  const language = canvas.ownerDocument.documentElement.lang;
  const colour = el('select', { 'aria-label': t('editorColour') }, REGION_COLOURS.map((c) => el('option', { value: c, text: colourName(c, language) })));
  const problem = el('p', { className: 'error-text', role: 'status' });
  const nameInput = el('input', { type: 'text', value: arena.kind === 'continuous' ? `${arena.name}-mine` : '', 'aria-label': t('editorName') });
  const titleInput = el('input', { type: 'text', value: `${arena.title || arena.name} (${t('editorMine')})`, 'aria-label': t('editorTitle') });
  const toolButtons = TOOLS.map((name) => el('button', {
    type: 'button', 'aria-pressed': String(name === tool), 'data-tool': name, text: t(`tool_${name}`),
    onclick: () => { tool = name; refreshTools(); },
  }));
  const undo = el('button', { type: 'button', text: t('undo'), onclick: () => { model.undo(); selected = null; draw(); } });
  const redo = el('button', { type: 'button', text: t('redo'), onclick: () => { model.redo(); selected = null; draw(); } });
  const remove = el('button', { type: 'button', text: t('deleteShape'), onclick: () => { model.remove(selected); selected = null; draw(); } });
  const turn = el('button', { type: 'button', text: t('turnStart'), onclick: () => { model.turnStart(); draw(); } });

  function refreshTools() {
    for (const button of toolButtons) button.setAttribute('aria-pressed', String(button.dataset.tool === tool));
    colour.disabled = tool !== 'regions';
  }

  function outline(ctx, shape, style) {
    if (!shape) return;
    ctx.save();
    ctx.strokeStyle = style;
    ctx.lineWidth = 3;
    ctx.setLineDash([6, 4]);
    if (shape.shape === 'polygon') {
      ctx.beginPath();
      shape.points.forEach(([x, y], i) => {
        const p = transform.worldToCanvas(x, y);
        if (i === 0) ctx.moveTo(p.x, p.y);
        else ctx.lineTo(p.x, p.y);
      });
      ctx.closePath();
      ctx.stroke();
    } else {
      const p = transform.worldToCanvas(shape.x, shape.y);
      ctx.strokeRect(p.x, p.y, transform.toCanvasLength(shape.w), transform.toCanvasLength(shape.h));
    }
    ctx.restore();
  }

  function draw() {
    const ctx = canvas.getContext('2d');
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    ({ transform } = drawScene(ctx, { arena: model.arena, show: { robot: true, sensors: false, trail: false, heatmap: false, legend: false, grid: true } }));
    const shape = selected && (selected.layer === 'goal' ? model.arena.goal : selected.layer === 'start' ? null : model.arena[selected.layer][selected.index]);
    outline(ctx, shape, '#5b4fe0');
    outline(ctx, preview, '#ffb020');
    undo.disabled = !model.canUndo;
    redo.disabled = !model.canRedo;
    remove.disabled = !selected || selected.layer === 'start';
  }

  function worldPoint(event) {
    const box = canvas.getBoundingClientRect();
    const x = ((event.clientX - box.left) / box.width) * canvas.width;
    const y = ((event.clientY - box.top) / box.height) * canvas.height;
    return transform.canvasToWorld(x, y);
  }

  canvas.addEventListener('pointerdown', (event) => {
    canvas.setPointerCapture(event.pointerId);
    const point = worldPoint(event);
    problem.textContent = '';
    if (tool === 'start') {
      model.setStart(point);
    } else if (tool === 'move') {
      selected = model.hitTest(point);
      if (selected) {
        model.beginDrag(selected);
        gesture = { kind: 'drag', from: point };
      }
    } else {
      gesture = { kind: 'draw', from: point };
    }
    draw();
  });
  canvas.addEventListener('pointermove', (event) => {
    if (!gesture) return;
    const point = worldPoint(event);
    if (gesture.kind === 'drag') {
      model.dragBy(point.x - gesture.from.x, point.y - gesture.from.y);
    } else {
      const a = model.snapPoint(gesture.from);
      const b = model.snapPoint(point);
      preview = { shape: 'rect', x: Math.min(a.x, b.x), y: Math.min(a.y, b.y), w: Math.abs(a.x - b.x), h: Math.abs(a.y - b.y) };
    }
    draw();
  });
  canvas.addEventListener('pointerup', (event) => {
    if (!gesture) return;
    const point = worldPoint(event);
    if (gesture.kind === 'drag') model.endDrag();
    else selected = model.addRect(tool, gesture.from, point, tool === 'regions' ? colour.value : undefined);
    gesture = null;
    preview = null;
    draw();
  });
  canvas.addEventListener('keydown', (event) => {
    const mod = event.ctrlKey || event.metaKey;
    if (mod && event.key.toLowerCase() === 'z') model[event.shiftKey ? 'redo' : 'undo']();
    else if (mod && event.key.toLowerCase() === 'y') model.redo();
    else if ((event.key === 'Delete' || event.key === 'Backspace') && selected) {
      model.remove(selected);
      selected = null;
    } else return;
    event.preventDefault();
    draw();
  });

  function finishValue() {
    try {
      model.setNames({ name: nameInput.value.trim(), title: titleInput.value.trim() });
      return model.result();
    } catch (err) {
      if (!err.userFacing) throw err;
      model.undo(); // the names go with the next try
      problem.textContent = err.message;
      return undefined;
    }
  }

  return dialogs.open({
    title: t('editorTitleBar'),
    wide: true,
    body: () => {
      refreshTools();
      queueMicrotask(draw);
      return el('div', { className: 'editor' }, [
        el('div', { className: 'editor-tools', role: 'toolbar', 'aria-label': t('editorTools') }, [...toolButtons, colour, turn, undo, redo, remove]),
        canvas,
        el('p', { className: 'small', text: t('editorHelp') }),
        el('div', { className: 'editor-names' }, [
          el('label', {}, [el('span', { text: t('editorName') }), nameInput]),
          el('label', {}, [el('span', { text: t('editorTitle') }), titleInput]),
        ]),
        problem,
      ]);
    },
    buttons: [{ label: t('useArena'), primary: true, value: finishValue }],
    focus: '.editor-canvas',
  });
}

module.exports = { editArena };
