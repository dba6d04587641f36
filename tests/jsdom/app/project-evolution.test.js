'use strict';
// The evolve panel's settings travel with the project, wired as main.js wires them: Open fills
// the panel, a change in the panel is an unsaved edit, Save writes it, and a file with a bad
// evolution section is refused by name while the open project stays as it was.
const { createProjectSession } = require('../../../app/renderer/project-session');
const { createFileActions } = require('../../../app/renderer/file-actions');
const { newProject, serializeProject } = require('../../../app/renderer/project-format');
const { fakeHost } = require('./project-host-double');
const { mountTestPanel, setField } = require('../evolve/panel-fixture');

function openApp() {
  const host = fakeHost();
  const { panel, $ } = mountTestPanel();
  const doc = { project: newProject({ title: 'Start' }) };
  const told = [];
  const session = createProjectSession({ host });
  const snapshot = () => ({ ...doc.project });
  const loadProject = (project) => {
    doc.project = project;
    panel.showEvolution(project.evolution);
  };
  panel.onEvolutionChange((evolution) => {
    doc.project = { ...doc.project, evolution };
    session.edited(snapshot());
  });
  const dialogs = {
    choose: async () => { throw new Error('the test opens by name'); },
    confirm: async () => true,
    tell: (title, message) => told.push(message),
    ask: async () => null,
  };
  const actions = createFileActions({
    host, session, dialogs, t: (key) => key, toast: () => {}, snapshot, loadProject,
    setTitle: () => {}, arenaNames: ['colour', 'maze1'], blankProject: () => newProject({ title: 'Blank' }),
  });
  loadProject(doc.project);
  return { host, panel, $, doc, session, actions, told };
}

const lesson = () => ({
  ...newProject({ title: 'Lesson' }),
  evolution: { ...newProject().evolution, fitness: 'maze', arenas: ['maze1'], grammar: 'maze', population: 250, generations: 30, seed: 4 },
});

beforeEach(() => jest.useFakeTimers());
afterEach(() => jest.useRealTimers());

test('opening a project shows its settings; a change makes it unsaved and Save writes it', async () => {
  const app = openApp();
  app.host.files.set('lesson.evobot', serializeProject(lesson()));
  await app.actions.openNamed('lesson.evobot');
  expect([app.$('ev-population').value, app.$('ev-generations').value, app.$('ev-seed').value, app.$('ev-grammar').value]).toEqual(['250', '30', '4', 'maze']);
  expect(app.session.state).toMatchObject({ fileName: 'lesson.evobot', dirty: false });

  setField(app.$('ev-population'), '120');
  expect(app.session.state.dirty).toBe(true);
  await app.actions.save();
  expect(app.session.state.dirty).toBe(false);
  const saved = JSON.parse(app.host.files.get('lesson.evobot'));
  expect(saved.evolution).toEqual({ ...lesson().evolution, population: 120 });
});

test('New shows the panel\'s defaults again', async () => {
  const app = openApp();
  app.host.files.set('lesson.evobot', serializeProject(lesson()));
  await app.actions.openNamed('lesson.evobot');
  await app.actions.newProject();
  expect(app.$('ev-population').value).toBe(String(newProject().evolution.population));
  expect(app.$('ev-grammar').value).toBe(newProject().evolution.grammar);
});

test('a malformed evolution section is refused by file and field; the open project and its unsaved edit stay', async () => {
  const app = openApp();
  app.host.files.set('lesson.evobot', serializeProject(lesson()));
  await app.actions.openNamed('lesson.evobot');
  setField(app.$('ev-generations'), '8');
  const broken = lesson();
  broken.evolution.population = 'lots';
  app.host.files.set('broken.evobot', serializeProject(broken));
  await app.actions.openNamed('broken.evobot');
  expect(app.told).toEqual(['broken.evobot: evolution.population: expected a whole number from 2 to 1000000, got "lots"']);
  expect(app.session.state).toMatchObject({ fileName: 'lesson.evobot', dirty: true });
  expect(app.doc.project.evolution).toMatchObject({ population: 250, generations: 8 });
  expect([app.$('ev-population').value, app.$('ev-generations').value]).toEqual(['250', '8']);
  app.host.files.set('unknown.evobot', serializeProject({ ...broken, evolution: { ...lesson().evolution, grammar: 'dance' } }));
  await app.actions.openNamed('unknown.evobot');
  expect(app.told[1]).toMatch(/^unknown\.evobot: evolution\.grammar: expected one of toolbox, maze, .*, got "dance"$/);
  expect(app.doc.project.title).toBe('Lesson');
});
