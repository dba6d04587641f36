'use strict';
// Issue 15, points 9 and 10: concurrent saves never lose an edit; a failed save leaves no temp
// file; temp files of killed saves are swept; the recent list never fails a save or an open.
const fs = require('fs');
const fsp = require('fs/promises');
const os = require('os');
const path = require('path');
const { spawnSync } = require('child_process');
const { createProjectStore } = require('../../app/host/project-store');
const { contentHash } = require('../../app/host/atomic-file');

const dirs = [];
const tempDir = () => { const d = fs.mkdtempSync(path.join(os.tmpdir(), 'evobot-store-')); dirs.push(d); return d; };
afterEach(() => jest.restoreAllMocks());
afterAll(() => dirs.forEach((d) => fs.rmSync(d, { recursive: true, force: true })));
const tempFiles = (dir) => fs.readdirSync(dir).filter((n) => n.endsWith('.tmp'));

test('two saves of one file at the same moment: one is saved, the other told of the conflict (50 trials)', async () => {
  const dir = tempDir();
  const store = createProjectStore(dir);
  for (let trial = 0; trial < 50; trial++) {
    const name = `p${trial % 5}.evobot`;
    const { hash } = await store.write(name, `base ${trial}`, null, true);
    const results = await Promise.allSettled([store.write(name, `tab A ${trial}`, hash, false), store.write(name, `tab B ${trial}`, hash, false)]);
    const saved = results.filter((r) => r.status === 'fulfilled');
    const refused = results.filter((r) => r.status === 'rejected');
    expect(saved).toHaveLength(1);
    expect(refused.map((r) => r.reason.code)).toEqual(['conflict']);
    expect(contentHash(fs.readFileSync(path.join(dir, name), 'utf8'))).toBe(saved[0].value.hash);
  }
  expect(tempFiles(dir)).toEqual([]);
}, 120000); // each save syncs to disk: slow on a loaded machine, not timed

test('a save that fails (disk full) removes its temp file, says why, and the next save works', async () => {
  const dir = tempDir();
  const store = createProjectStore(dir);
  const { hash } = await store.write('full.evobot', 'the old version', null, false);
  const realOpen = fsp.open;
  jest.spyOn(fsp, 'open').mockImplementationOnce(async (file, flags) => {
    const handle = await realOpen(file, flags);
    return {
      writeFile: async () => { await handle.writeFile('half a proj', 'utf8'); throw Object.assign(new Error('ENOSPC: no space left on device, write'), { code: 'ENOSPC' }); },
      sync: () => handle.sync(),
      close: () => handle.close(),
    };
  });
  await expect(store.write('full.evobot', 'the new version', hash, false)).rejects.toMatchObject({
    code: 'save-failed', message: "'full.evobot' could not be saved: the disk is full. The file on disk is as it was.",
  });
  expect(tempFiles(dir)).toEqual([]);
  expect(fs.readFileSync(path.join(dir, 'full.evobot'), 'utf8')).toBe('the old version');
  await store.write('full.evobot', 'the new version', hash, false);
  expect(fs.readFileSync(path.join(dir, 'full.evobot'), 'utf8')).toBe('the new version');
});

test('temp files of a killed save are swept when the folder is opened; a live writer\'s are kept', async () => {
  const dir = tempDir();
  const dead = spawnSync(process.execPath, ['-e', 'process.stdout.write(String(process.pid))']).stdout.toString();
  const orphans = Array.from({ length: 25 }, (_, i) => `.p.evobot.${dead}.${i}.tmp`);
  for (const name of orphans) fs.writeFileSync(path.join(dir, name), 'x'.repeat(1000));
  const live = `.q.evobot.${process.pid}.999.tmp`;
  fs.writeFileSync(path.join(dir, live), 'being written');
  await createProjectStore(dir).list();
  expect(tempFiles(dir)).toEqual([live]);
});

test('a recent list that cannot be written fails neither the save (after its rename) nor the open', async () => {
  const dir = tempDir();
  const store = createProjectStore(dir);
  const realRename = fsp.rename;
  jest.spyOn(fsp, 'rename').mockImplementation(async (from, to) => {
    if (to.endsWith('.evobot-recent.json')) throw Object.assign(new Error('EROFS: read-only file system'), { code: 'EROFS' });
    return realRename(from, to);
  });
  const saved = await store.write('kept.evobot', 'saved text', null, false);
  expect(saved).toEqual({ name: 'kept.evobot', hash: contentHash('saved text') });
  expect(await store.read('kept.evobot')).toMatchObject({ text: 'saved text' });
  expect(tempFiles(dir)).toEqual([]);
});

test('opening a project in a folder where nothing can be written works', async () => {
  const dir = tempDir();
  fs.writeFileSync(path.join(dir, 'lesson.evobot'), 'a handout');
  const store = createProjectStore(dir);
  jest.spyOn(fsp, 'open').mockImplementation(async () => { throw Object.assign(new Error('EACCES: permission denied'), { code: 'EACCES' }); });
  expect(await store.read('lesson.evobot')).toMatchObject({ name: 'lesson.evobot', text: 'a handout' });
  expect((await store.list()).map((r) => r.name)).toEqual(['lesson.evobot']);
  await expect(store.write('lesson.evobot', 'changed', contentHash('a handout'), false)).rejects.toMatchObject({ code: 'save-failed', message: expect.stringContaining('permission denied') });
});
