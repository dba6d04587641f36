/**
 * @jest-environment node
 */
'use strict';
// The host side runs in Node (both shells), so this file opts out of jsdom.
const fs = require('fs');
const os = require('os');
const path = require('path');
const { createHandlers, dispatch } = require('../../../app/host/handlers');
const { createProjectStore } = require('../../../app/host/project-store');

const made = [];
afterAll(() => made.forEach((dir) => fs.rmSync(dir, { recursive: true, force: true })));

function setup() {
  const root = fs.mkdtempSync(path.join(os.tmpdir(), 'evobot-host-'));
  made.push(root);
  const examplesDir = path.join(root, 'examples');
  fs.mkdirSync(examplesDir);
  fs.writeFileSync(path.join(examplesDir, 'roamer.txt'), '; Subsumption roamer\nforward\n');
  const projects = path.join(root, 'projects');
  const handlers = createHandlers({ store: createProjectStore(projects), examplesDir, shell: 'web', version: '0.0.0' });
  return { call: (method, params) => dispatch(handlers, method, params), projects };
}

describe('host handler table', () => {
  test('saves, lists and reads projects, newest first in the recent list', async () => {
    const { call } = setup();
    const a = await call('projects.write', { name: 'A.evobot', text: 'one', baseHash: null });
    await call('projects.write', { name: 'B.evobot', text: 'two', baseHash: null });
    expect((await call('projects.list')).map((f) => f.name)).toEqual(['A.evobot', 'B.evobot']);
    const read = await call('projects.read', { name: 'A.evobot' });
    expect(read).toEqual({ name: 'A.evobot', text: 'one', hash: a.hash });
    expect(await call('projects.recent')).toEqual(['A.evobot', 'B.evobot']);
  });

  test('never overwrites a file silently: a new save of an existing name, or a stale hash, is a conflict', async () => {
    const { call, projects } = setup();
    const first = await call('projects.write', { name: 'P.evobot', text: 'v1', baseHash: null });
    await expect(call('projects.write', { name: 'P.evobot', text: 'x', baseHash: null })).rejects.toMatchObject({ code: 'conflict' });
    fs.writeFileSync(path.join(projects, 'P.evobot'), 'changed by someone else');
    await expect(call('projects.write', { name: 'P.evobot', text: 'v2', baseHash: first.hash }))
      .rejects.toThrow("'P.evobot' was changed outside this window since you opened it.");
    expect(fs.readFileSync(path.join(projects, 'P.evobot'), 'utf8')).toBe('changed by someone else');
    await call('projects.write', { name: 'P.evobot', text: 'v2', baseHash: null, overwrite: true });
    expect(fs.readFileSync(path.join(projects, 'P.evobot'), 'utf8')).toBe('v2');
  });

  test('writes leave no temporary files behind', async () => {
    const { call, projects } = setup();
    await call('projects.write', { name: 'T.evobot', text: 'x', baseHash: null });
    await call('autosave.save', { text: 'draft' });
    expect(fs.readdirSync(projects).filter((f) => f.endsWith('.tmp'))).toEqual([]);
  });

  test('the autosave slot keeps one draft until cleared', async () => {
    const { call } = setup();
    expect(await call('autosave.load')).toEqual({ text: null });
    await call('autosave.save', { text: 'draft 1' });
    await call('autosave.save', { text: 'draft 2' });
    expect(await call('autosave.load')).toEqual({ text: 'draft 2' });
    await call('autosave.clear');
    expect(await call('autosave.load')).toEqual({ text: null });
  });

  test('lists the examples with their titles', async () => {
    const { call } = setup();
    expect(await call('examples.list')).toEqual([
      { file: 'roamer.txt', kind: 'program', title: 'Subsumption roamer', text: '; Subsumption roamer\nforward\n' },
    ]);
  });

  test.each([
    ['projects.read', { name: '../secret.evobot' }, "projects.read: 'name' must be a file name ending in .evobot, without folders"],
    ['projects.read', { name: '.hidden.evobot' }, "'name' must be a file name ending in .evobot"],
    ['projects.read', { name: 'a.txt' }, "'name' must be a file name ending in .evobot"],
    ['projects.read', {}, "projects.read: 'name' is missing"],
    ['projects.write', { name: 'a.evobot', text: 1, baseHash: null }, "'text' must be a text of at most 8 MiB (in UTF-8)"],
    ['projects.write', { name: 'a.evobot', text: 'x', baseHash: 'nope' }, "'baseHash' must be a content hash"],
    ['projects.list', { extra: 1 }, "projects.list: unknown parameter 'extra'"],
    ['projects.list', [], 'projects.list: params must be an object'],
    ['fs.readFile', {}, "unknown host method 'fs.readFile'"],
    ['toString', {}, "unknown host method 'toString'"],
  ])('refuses %s %j', async (method, params, message) => {
    const { call } = setup();
    await expect(call(method, params)).rejects.toThrow(message);
  });

  test('a missing project is a clear error', async () => {
    const { call } = setup();
    await expect(call('projects.read', { name: 'Nope.evobot' })).rejects.toThrow("There is no project called 'Nope.evobot'.");
  });
});
