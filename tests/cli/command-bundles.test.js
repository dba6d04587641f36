'use strict';
// cli/command-bundles.js: a command run from its one-file bundle answers exactly as from its
// sources (output, exit codes, usage errors), a bundle whose sources changed is not used, and
// `bin/evobot.js` runs from the bundle and keeps its code cache.
const fs = require('fs');
const os = require('os');
const path = require('path');
const { execFileSync } = require('child_process');
const { main } = require('../../cli/main');
const { buildBundle, loadBundle, bundledCommand, withSourcePaths, CACHE_DIR } = require('../../cli/command-bundles');

const ROOT = path.join(__dirname, '..', '..');
const RUN_ARGS = ['--arena', 'maze1', '--program', path.join(ROOT, 'examples', 'maze1-solution.txt'), '--json'];

jest.setTimeout(120000); // esbuild and child processes on a loaded machine

function capture() {
  const io = { out: '', err: '', stdout: (s) => { io.out += s; }, stderr: (s) => { io.err += s; }, readStdin: async () => '' };
  return io;
}

let dir;
beforeAll(() => { dir = fs.mkdtempSync(path.join(os.tmpdir(), 'evobot-bundles-')); });
afterAll(() => fs.rmSync(dir, { recursive: true, force: true }));

test('a bundled command prints what its sources print, and reports usage errors the same way', async () => {
  fs.writeFileSync(path.join(dir, 'run-0123456789abcdef.v8'), 'an earlier bundle\'s code cache');
  expect(await buildBundle('run', dir)).toBe(path.join(dir, 'run.js'));
  expect(fs.existsSync(path.join(dir, 'run-0123456789abcdef.v8'))).toBe(false);
  const run = loadBundle('run', dir);
  const bundled = capture();
  const source = capture();
  expect(await run(RUN_ARGS, bundled)).toBe(0);
  expect(await main(['run', ...RUN_ARGS], source)).toBe(0);
  expect(bundled.out).toBe(source.out);
  expect(JSON.parse(bundled.out).goalReached).toBe(true);

  const badBundled = capture();
  const badSource = capture();
  expect(await run(['--arena', 'maze1'], badBundled)).toBe(2);
  expect(await main(['run', '--arena', 'maze1'], badSource)).toBe(2);
  expect(badBundled.err).toBe(badSource.err);
  expect(badBundled.err).toMatch(/--program <file\|-> is required/);

  const helpBundled = capture();
  const helpSource = capture();
  expect(await run(['--help'], helpBundled)).toBe(0);
  expect(await main(['run', '--help'], helpSource)).toBe(0);
  expect(helpBundled.out).toBe(helpSource.out);
  expect(helpBundled.out).toMatch(/^usage: evobot run --arena <name\|file> --program <file\|->/);
});

test('a bundle is not used once a source file in it changed, nor by another Node', () => {
  const file = path.join(dir, 'run.js');
  const text = fs.readFileSync(file, 'utf8');
  const newline = text.indexOf('\n');
  const manifest = JSON.parse(text.slice('//evobot-bundle '.length, newline));
  expect(manifest.inputs.map(([f]) => f)).toEqual(expect.arrayContaining(['cli/commands/run.js', 'sim/run-program.js', 'lang/machine.js']));
  const edited = { ...manifest, inputs: manifest.inputs.map(([f, size, mtime]) => (f === 'lang/machine.js' ? [f, size + 1, mtime] : [f, size, mtime])) };
  fs.writeFileSync(file, `//evobot-bundle ${JSON.stringify(edited)}${text.slice(newline)}`);
  expect(loadBundle('run', dir)).toBeNull();
  fs.writeFileSync(file, `//evobot-bundle ${JSON.stringify({ ...manifest, node: 'v0.0.0' })}${text.slice(newline)}`);
  expect(loadBundle('run', dir)).toBeNull();
  fs.writeFileSync(file, text);
  expect(typeof loadBundle('run', dir)).toBe('function');
});

test('commands that load files by name or run for long are not bundled', async () => {
  expect(await bundledCommand('bench', dir)).toBeNull();
  expect(await bundledCommand('nxt', dir)).toBeNull();
  expect(await bundledCommand('no-such-command', dir)).toBeNull();
});

test("source paths stay the file's own, after its 'use strict' and on its first line", () => {
  const text = "'use strict';\nconst x = __dirname;\n";
  const out = withSourcePaths(text, '/a/b/c.js');
  expect(out.startsWith("'use strict'; var __dirname = \"/a/b\", __filename = \"/a/b/c.js\";")).toBe(true);
  expect(out.split('\n')).toHaveLength(text.split('\n').length);
  expect(withSourcePaths('x = __filename;', '/a/b/c.js')).toBe('var __dirname = "/a/b", __filename = "/a/b/c.js"; x = __filename;');
});

test('bin/evobot.js answers from the bundle, with its code cache kept beside it and taken as it is', () => {
  const evobot = (env) => execFileSync(process.execPath, [path.join(ROOT, 'bin', 'evobot.js'), 'arenas', '--json'], { encoding: 'utf8', env: { ...process.env, ...env } });
  const fromSource = evobot({ EVOBOT_BUNDLES: '0' });
  expect(evobot({})).toBe(fromSource);
  expect(fs.existsSync(path.join(CACHE_DIR, 'arenas.js'))).toBe(true);
  const caches = () => fs.readdirSync(CACHE_DIR).filter((f) => /^arenas-[0-9a-f]+\.v8$/.test(f)).map((f) => [f, fs.statSync(path.join(CACHE_DIR, f)).mtimeMs]);
  expect(caches()).toHaveLength(1);
  expect(evobot({})).toBe(fromSource);
  // V8 rejects a cache made under other flags (bin/evobot.js sets its own) and it is then written
  // again at every start: a kept cache is one the next start accepted.
  const kept = caches();
  expect(evobot({})).toBe(fromSource);
  expect(caches()).toEqual(kept);
});
