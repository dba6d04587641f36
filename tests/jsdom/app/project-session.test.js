'use strict';
const { createProjectSession, AUTOSAVE_DELAY_MS } = require('../../../app/renderer/project-session');
const { newProject, serializeProject } = require('../../../app/renderer/project-format');
const { fakeHost } = require('./project-host-double');

describe('project session', () => {
  beforeEach(() => jest.useFakeTimers());
  afterEach(() => jest.useRealTimers());

  test('an edit is autosaved after a short pause, with its file binding', async () => {
    const host = fakeHost();
    const states = [];
    const session = createProjectSession({ host, onState: (s) => states.push(s) });
    await session.saveAs(newProject({ title: 'A' }), 'A.evobot');
    const edited = newProject({ title: 'A', text: 'forward\n' });
    session.edited(edited);
    expect(session.state).toEqual({ fileName: 'A.evobot', dirty: true, autosaved: false });
    jest.advanceTimersByTime(AUTOSAVE_DELAY_MS);
    await session.flushAutosave();
    const slot = JSON.parse(host.autosave);
    expect(slot).toMatchObject({ format: 'evobot-autosave', fileName: 'A.evobot', dirty: true, project: edited });
    expect(states[states.length - 1]).toEqual({ fileName: 'A.evobot', dirty: true, autosaved: true });
  });

  test('recovering the slot restores the project and whether it was saved', async () => {
    const host = fakeHost();
    const first = createProjectSession({ host });
    await first.saveAs(newProject({ title: 'B' }), 'B.evobot');
    first.edited(newProject({ title: 'B', text: 'left\n' }));
    await first.flushAutosave();
    const second = createProjectSession({ host: { call: host.call.bind(host) } });
    const { project, wasDirty } = await second.recover();
    expect(project.program.text).toBe('left\n');
    expect(wasDirty).toBe(true);
    expect(second.state.fileName).toBe('B.evobot');
    // The recovered binding still saves over the same file without a conflict.
    await second.save(project);
    expect(JSON.parse(host.files.get('B.evobot')).program.text).toBe('left\n');
  });

  test('save before any file asks for a name; a changed file on disk is a conflict', async () => {
    const host = fakeHost();
    const session = createProjectSession({ host });
    await expect(session.save(newProject())).rejects.toMatchObject({ code: 'no-file' });
    await session.saveAs(newProject({ title: 'C' }), 'C.evobot');
    host.files.set('C.evobot', 'changed elsewhere');
    await expect(session.save(newProject({ title: 'C2' }))).rejects.toMatchObject({ code: 'conflict' });
    expect(host.files.get('C.evobot')).toBe('changed elsewhere');
    await expect(session.saveAs(newProject(), 'C.evobot')).rejects.toMatchObject({ code: 'conflict' });
    await session.saveAs(newProject({ title: 'C3' }), 'C.evobot', { overwrite: true });
    expect(JSON.parse(host.files.get('C.evobot')).title).toBe('C3');
  });

  test('opening a damaged file rejects and keeps the current binding', async () => {
    const host = fakeHost();
    const session = createProjectSession({ host });
    await session.saveAs(newProject({ title: 'D' }), 'D.evobot');
    host.files.set('X.evobot', '{ not json');
    await expect(session.open('X.evobot')).rejects.toThrow(/X\.evobot is damaged/);
    expect(session.state.fileName).toBe('D.evobot');
    host.files.set('Y.evobot', serializeProject(newProject({ title: 'Y' })));
    expect((await session.open('Y.evobot')).title).toBe('Y');
    expect(session.state).toMatchObject({ fileName: 'Y.evobot', dirty: false });
  });

  test('an empty or damaged autosave slot', async () => {
    const host = fakeHost();
    expect(await createProjectSession({ host }).recover()).toBeNull();
    await host.call('autosave.save', { text: '{oops' });
    await expect(createProjectSession({ host }).recover()).rejects.toThrow('The autosaved work could not be read');
  });
});
