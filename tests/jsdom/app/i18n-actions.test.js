'use strict';
// The arena picker, the arena title under the view and the Examples dialog speak the UI's
// language; a custom arena and a teacher's own example keep the titles they were given.
const { createI18n } = require('../../../app/renderer/i18n');
const { createArenaActions } = require('../../../app/renderer/arena-actions');
const { createFileActions } = require('../../../app/renderer/file-actions');
const { TITLES } = require('../../../app/renderer/arena-titles');
const { listArenas, getArena } = require('../../../sim/arenas');
const { newProject } = require('../../../app/renderer/project-format');

function arenaActionsIn(i18n, project) {
  const doc = { project };
  const shown = { tiles: null };
  const dialogs = { pickTile: async (title, tiles) => { shown.tiles = { title, labels: tiles.map((tile) => tile.label) }; return null; } };
  const title = document.createElement('strong');
  const actions = createArenaActions({
    doc, dialogs, t: i18n.t, language: () => i18n.language, toast: () => {}, builtIn: listArenas(),
    currentArena: () => doc.project.arena.custom || getArena(doc.project.arena.name),
    elements: { title, thumb: { width: 48, height: 48, getContext: () => ({ clearRect() {} }) }, file: document.createElement('input') },
    renderThumbnail: () => {}, onArenaChanged: () => {}, arenaView: null, titleOf: () => doc.project.title,
  });
  return { actions, title, shown };
}

describe('arena titles in the UI language', () => {
  test('the picker and the title under the view name built-in arenas in the language, and follow a switch', async () => {
    const i18n = createI18n('de');
    const { actions, title, shown } = arenaActionsIn(i18n, newProject({ arena: 'maze1' }));
    actions.showCurrent();
    expect(title.textContent).toBe('Labyrinth I');
    await actions.pick();
    expect(shown.tiles).toEqual({ title: i18n.t('arenaTitle'), labels: listArenas().map((a) => TITLES.de[a.name]) });
    i18n.setLanguage('fr');
    actions.showCurrent();
    expect(title.textContent).toBe('Labyrinthe I');
    i18n.setLanguage('en');
    actions.showCurrent();
    expect(title.textContent).toBe('Maze I');
  });

  test('a custom arena keeps its own title, even when it shares a built-in\'s name', async () => {
    const i18n = createI18n('de');
    const custom = { ...getArena('maze1'), title: 'My own maze' };
    const project = newProject({ arena: 'maze1' });
    const { actions, title, shown } = arenaActionsIn(i18n, { ...project, arena: { name: 'maze1', custom } });
    actions.showCurrent();
    expect(title.textContent).toBe('My own maze');
    await actions.pick();
    expect(shown.tiles.labels.at(-1)).toBe('My own maze');
    expect(shown.tiles.labels[0]).toBe('Labyrinth I');
  });
});

describe('the Examples dialog in the UI language', () => {
  function fileActionsIn(i18n, examples, pick) {
    const loaded = [];
    const shown = {};
    const actions = createFileActions({
      host: { call: async (method) => (method === 'examples.list' ? examples : []) },
      session: { state: { dirty: false }, replace: () => {} },
      dialogs: { choose: async (title, sections, emptyText) => { Object.assign(shown, { title, sections, emptyText }); return pick(sections); } },
      t: i18n.t, has: i18n.has, language: () => i18n.language, toast: () => {},
      snapshot: () => ({}), loadProject: (project) => loaded.push(project), setTitle: () => {},
      arenaNames: listArenas().map((a) => a.name), blankProject: () => newProject(),
    });
    return { actions, loaded, shown };
  }

  test('shipped examples are listed and opened under their title in the language; others keep theirs', async () => {
    const examples = [
      { file: 'maze3-solution.txt', kind: 'program', title: 'Maze III solution evolved by Grammatical Evolution', text: 'forward\n' },
      { file: 'my-roamer.txt', kind: 'program', title: 'My roamer', text: 'forward\n' },
    ];
    const i18n = createI18n('fr');
    const { actions, loaded, shown } = fileActionsIn(i18n, examples, (sections) => sections[0].items[0].value);
    await actions.examples();
    expect(shown.sections[0].items.map((item) => [item.label, item.detail])).toEqual([
      ['Solution du labyrinthe III', 'maze3-solution.txt'], ['My roamer', 'my-roamer.txt'],
    ]);
    expect(loaded.map((p) => [p.title, p.arena.name])).toEqual([['Solution du labyrinthe III', 'maze3']]);
  });

  test('an empty examples folder says so in the language', async () => {
    const i18n = createI18n('de');
    const { actions, shown } = fileActionsIn(i18n, [], () => null);
    await actions.examples();
    expect(shown.emptyText).toBe('Keine Beispiele gefunden.');
  });
});
