'use strict';
const { createArenaEditorModel } = require('../../../app/renderer/arena-editor-model');
const { getArena, validateArena } = require('../../../sim/arenas');

const editorOn = (name) => createArenaEditorModel(getArena(name), { validate: validateArena });

describe('arena editor model', () => {
  test('draws snapped walls, obstacles, regions and the goal; each is one undo step', () => {
    const model = editorOn('maze1');
    const walls = model.arena.walls.length;
    const ref = model.addRect('walls', { x: 12, y: 18 }, { x: 47, y: 3 });
    expect(model.arena.walls[ref.index]).toMatchObject({ shape: 'rect', x: 10, y: 0, w: 40, h: 20 });
    model.addRect('regions', { x: 0, y: 0 }, { x: 30, y: 30 }, 'blue');
    expect(model.arena.regions[model.arena.regions.length - 1].colour).toBe('blue');
    model.addRect('goal', { x: 100, y: 100 }, { x: 120, y: 120 });
    expect(model.arena.goal).toMatchObject({ x: 100, y: 100, w: 20, h: 20, colour: 'yellow' });
    model.undo();
    model.undo();
    model.undo();
    expect(model.arena.walls).toHaveLength(walls);
    model.redo();
    expect(model.arena.walls).toHaveLength(walls + 1);
  });

  test('a zero-size drag adds nothing and a click-drag without movement is no edit', () => {
    const model = editorOn('colour');
    expect(model.addRect('obstacles', { x: 11, y: 11 }, { x: 12, y: 12 })).toBeNull();
    const ref = model.hitTest({ x: model.arena.start[0].x, y: model.arena.start[0].y });
    expect(ref).toEqual({ layer: 'start' });
    model.beginDrag(ref);
    model.endDrag();
    expect(model.canUndo).toBe(false);
  });

  test('dragging moves a shape by whole cells and is undone in one step', () => {
    const model = editorOn('maze1');
    const ref = model.addRect('obstacles', { x: 120, y: 120 }, { x: 140, y: 140 });
    const at = model.hitTest({ x: 130, y: 130 });
    expect(at).toEqual(ref);
    model.beginDrag(at);
    model.dragBy(7, 3);
    model.dragBy(14, 26);
    model.endDrag();
    expect(model.arena.obstacles[ref.index]).toMatchObject({ x: 130, y: 150 });
    model.undo();
    expect(model.arena.obstacles[ref.index]).toMatchObject({ x: 120, y: 120 });
  });

  test('places and turns the start, removes shapes, and leaves the original arena alone', () => {
    const original = getArena('colour');
    const model = editorOn('colour');
    model.setStart({ x: 33, y: 48 }); // the colour arena's grid is 5 cm
    model.turnStart();
    expect(model.arena.start[0]).toMatchObject({ x: 35, y: 50, heading: (original.start[0].heading + 90) % 360 });
    expect(model.arena.start.slice(1)).toEqual(original.start.slice(1));
    const regions = model.arena.regions.length;
    model.remove({ layer: 'regions', index: 0 });
    expect(model.arena.regions).toHaveLength(regions - 1);
    expect(original.regions).toHaveLength(regions);
  });

  test('the result is validated like an arena file', () => {
    const model = editorOn('colour');
    model.setNames({ name: 'Mine!', title: 'Mine' });
    expect(() => model.result()).toThrow(/^Mine!\.json: name: /);
    model.setNames({ name: 'mine', title: 'Mine' });
    expect(model.result()).toMatchObject({ name: 'mine', title: 'Mine', kind: 'continuous' });
  });

  test('grid worlds are not edited here', () => {
    expect(() => editorOn('santa-fe')).toThrow('only continuous arenas');
  });
});
