'use strict';
// Issue 15, point 11: robot.connect opens only serial ports and our own emulators; static files
// never follow a symlink out of the served folder; project names carry no control or bidi
// characters and no name Windows reserves.
const fs = require('fs');
const http = require('http');
const os = require('os');
const path = require('path');
const { isAllowedDevicePath } = require('../../app/host/device-path');
const { createRobotService } = require('../../app/host/robot-service');
const { serveStatic } = require('../../app/web/static-files');
const { checkParams } = require('../../app/host/validate');
const { fileNameFor } = require('../../app/renderer/project-format');

describe('device paths', () => {
  test.each([
    ['/dev/ttyUSB0', true], ['/dev/ttyACM1', true], ['/dev/rfcomm0', true], ['/dev/cu.NXT-DevB', true], ['/dev/tty.NXT', true],
    ['COM3', true], ['\\\\.\\COM12', true],
    ['/dev/sda', false], ['/etc/passwd', false], ['/dev/mem', false], ['/dev/tty', false], ['/dev/ttyS0/../sda', false],
    ['ttyUSB0', false], ['/dev/pts/3', false], ['', false],
  ])('%s → %s', (device, allowed) => {
    expect(isAllowedDevicePath(device, [])).toBe(allowed);
  });

  test("a running emulator's pty is allowed by its registered path only", () => {
    expect(isAllowedDevicePath('/dev/pts/7', ['/dev/pts/7'])).toBe(true);
    expect(isAllowedDevicePath('/dev/pts/8', ['/dev/pts/7'])).toBe(false);
  });

  test('a serial-looking symlink to something else is not a serial port', () => {
    const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'evobot-dev-'));
    const link = path.join(dir, 'ttyUSB9');
    fs.symlinkSync('/etc/hostname', link);
    expect(isAllowedDevicePath(link, [])).toBe(false);
    fs.rmSync(dir, { recursive: true, force: true });
  });

  test('robot.connect refuses any other path before opening it', async () => {
    const opened = [];
    const service = createRobotService({ connectBrick: async (target) => { opened.push(target); throw new Error('not here'); } });
    await expect(service.connect({ port: '/etc/shadow' })).rejects.toMatchObject({
      code: 'bad-port', message: "could not connect to port /etc/shadow: it is neither a serial port nor an emulated NXT running here (see 'evobot nxt list')",
    });
    expect(opened).toEqual([]);
  });
});

describe('static files and symlinks', () => {
  // A real server, as the web host serves: the status of a GET.
  async function served(root, url) {
    const server = http.createServer((req, res) => serveStatic(root, req, res, {}));
    await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
    try {
      return await new Promise((resolve, reject) => {
        http.get({ host: '127.0.0.1', port: server.address().port, path: url }, (res) => { res.resume(); res.on('end', () => resolve(res.statusCode)); }).on('error', reject);
      });
    } finally {
      await new Promise((resolve) => server.close(resolve));
    }
  }

  test('a symlink out of the folder is not found; one inside it is served', async () => {
    const outside = fs.mkdtempSync(path.join(os.tmpdir(), 'evobot-secret-'));
    fs.writeFileSync(path.join(outside, 'secret.txt'), 'private');
    const root = fs.mkdtempSync(path.join(os.tmpdir(), 'evobot-root-'));
    fs.writeFileSync(path.join(root, 'index.html'), '<p>app</p>');
    fs.symlinkSync(path.join(outside, 'secret.txt'), path.join(root, 'leak.txt'));
    fs.symlinkSync(outside, path.join(root, 'media'));
    fs.symlinkSync(path.join(root, 'index.html'), path.join(root, 'alias.html'));
    expect(await served(root, '/leak.txt')).toBe(404);
    expect(await served(root, '/media/secret.txt')).toBe(404);
    expect(await served(root, '/alias.html')).toBe(200);
    expect(await served(root, '/index.html')).toBe(200);
    fs.rmSync(root, { recursive: true, force: true });
    fs.rmSync(outside, { recursive: true, force: true });
  });
});

describe('static files and the browser cache', () => {
  test('a file unchanged since the browser fetched it is answered 304 to its ETag; a rebuilt one is sent again', async () => {
    const root = fs.mkdtempSync(path.join(os.tmpdir(), 'evobot-root-'));
    const bundle = path.join(root, 'app.js');
    fs.writeFileSync(bundle, 'one();');
    const server = http.createServer((req, res) => serveStatic(root, req, res, {}));
    await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
    const get = (headers = {}) => new Promise((resolve, reject) => {
      http.get({ host: '127.0.0.1', port: server.address().port, path: '/app.js', headers }, (res) => {
        let body = '';
        res.on('data', (d) => { body += d; });
        res.on('end', () => resolve({ status: res.statusCode, etag: res.headers.etag, cache: res.headers['cache-control'], body }));
      }).on('error', reject);
    });
    try {
      const first = await get();
      expect(first).toMatchObject({ status: 200, body: 'one();', cache: 'no-cache', etag: expect.any(String) });
      expect(await get({ 'If-None-Match': first.etag })).toMatchObject({ status: 304, body: '', etag: first.etag });
      fs.writeFileSync(bundle, 'two(); two();');
      const rebuilt = await get({ 'If-None-Match': first.etag });
      expect(rebuilt).toMatchObject({ status: 200, body: 'two(); two();' });
      expect(rebuilt.etag).not.toBe(first.etag);
    } finally {
      await new Promise((resolve) => server.close(resolve));
      fs.rmSync(root, { recursive: true, force: true });
    }
  });
});

describe('project names', () => {
  const write = (name) => () => checkParams('projects.write', { name: 'projectName' }, { name });
  test.each([['CON.evobot'], ['nul.evobot'], ['Com1.evobot'], ['lpt9.backup.evobot'], ['evil\u202Egod.evobot'], ['tab\there.evobot'], ['bell\u0007.evobot'], ['zero\u200Bwidth.evobot']])('%j is refused', (name) => {
    expect(write(name)).toThrow(/projects\.write: 'name' must be a file name ending in \.evobot, without folders, control or bidi characters, and not a name Windows reserves/);
  });
  test.each([['Console.evobot'], ['Mein Roboter.evobot'], ['Über-İnsan.evobot'], ['com10.evobot']])('%j is fine', (name) => {
    expect(write(name)()).toEqual({ name });
  });
  test('a title that is a reserved name still gets a file name', () => {
    expect(fileNameFor('Con')).toBe('Con project.evobot');
    expect(fileNameFor('nul')).toBe('nul project.evobot');
    expect(fileNameFor('evil\u202Egod')).toBe('evilgod.evobot');
  });
});
