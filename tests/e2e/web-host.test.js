'use strict';
// The web host's guards, over real sockets: it serves only its renderer folder, only to
// itself (Host header), and the host API only to pages it served (Origin).
const fs = require('fs');
const os = require('os');
const path = require('path');
const http = require('http');
const WebSocket = require('ws');
const { startWebHost } = require('../../app/web/server');

let host;
let projectsDir;

beforeAll(async () => {
  projectsDir = fs.mkdtempSync(path.join(os.tmpdir(), 'evobot-web-'));
  host = await startWebHost({ port: 0, projectsDir, build: false });
});
afterAll(async () => {
  await host.close();
  fs.rmSync(projectsDir, { recursive: true, force: true });
});

function get(urlPath, headers = {}) {
  return new Promise((resolve, reject) => {
    const req = http.request({ host: '127.0.0.1', port: host.port, path: urlPath, headers }, (res) => {
      let body = '';
      res.on('data', (d) => { body += d; });
      res.on('end', () => resolve({ status: res.statusCode, headers: res.headers, body }));
    });
    req.on('error', reject);
    req.end();
  });
}

function connect(origin) {
  return new Promise((resolve) => {
    const ws = new WebSocket(`ws://127.0.0.1:${host.port}/host`, { origin });
    ws.on('open', () => resolve({ ws, opened: true }));
    ws.on('unexpected-response', (_req, res) => resolve({ opened: false, status: res.statusCode }));
    ws.on('error', () => resolve({ opened: false }));
  });
}

function call(ws, message) {
  return new Promise((resolve) => {
    ws.once('message', (data) => resolve(JSON.parse(String(data))));
    ws.send(typeof message === 'string' ? message : JSON.stringify(message));
  });
}

describe('web host', () => {
  test('serves the renderer page with its content security policy', async () => {
    const page = await get('/');
    expect(page.status).toBe(200);
    expect(page.headers['content-type']).toMatch(/text\/html/);
    expect(page.body).toMatch(/Content-Security-Policy[\s\S]*script-src 'self'/);
    expect(page.headers['x-frame-options']).toBe('DENY');
  });

  test('serves nothing outside the renderer folder', async () => {
    expect((await get('/../package.json')).status).toBe(404);
    expect((await get('/%2e%2e/%2e%2e/package.json')).status).toBe(404);
    expect((await get('/.hidden')).status).toBe(404);
  });

  test('refuses requests addressed to another host name (DNS rebinding)', async () => {
    expect((await get('/', { Host: 'evil.example:80' })).status).toBe(403);
    expect((await get('/', { Origin: 'http://evil.example' })).status).toBe(403);
  });

  test('refuses a WebSocket from another origin, or without one', async () => {
    expect(await connect('http://evil.example')).toEqual({ opened: false, status: 403 });
    expect((await connect(undefined)).opened).toBe(false);
  });

  test('answers host calls from its own origin, with clear errors for bad ones', async () => {
    const { ws, opened } = await connect(`http://127.0.0.1:${host.port}`);
    expect(opened).toBe(true);
    const info = await call(ws, { id: 1, method: 'app.info', params: {} });
    expect(info).toEqual({ id: 1, result: { shell: 'web', version: expect.any(String), projectsFolder: projectsDir } });
    const bad = await call(ws, { id: 2, method: 'projects.read', params: { name: '/etc/passwd' } });
    expect(bad.error).toMatchObject({ code: 'bad-request', message: expect.stringContaining("'name' must be a file name") });
    expect((await call(ws, 'not json')).error.message).toBe('host: a message must be JSON');
    expect((await call(ws, { method: 'app.info' })).error.message).toBe('host: a call needs an integer id');
    ws.close();
  });
});
