'use strict';
// Electron main process, kept thin: one sandboxed window, the shared host handler table
// behind one IPC channel, the menu, and no network at run time.
const path = require('path');
const { app, BrowserWindow, Menu, ipcMain, session } = require('electron');
const { createProjectStore } = require('./host/project-store');
const { createHandlers, dispatch, errorPayload } = require('./host/handlers');
const { createRobotService } = require('./host/robot-service');
const { buildRenderer, RENDERER_DIR } = require('./web/build-renderer');
const { menuTemplate } = require('./menu-template');

const INDEX_HTML = path.join(RENDERER_DIR, 'index.html');
const INDEX_URL = require('url').pathToFileURL(INDEX_HTML).href;

let mainWindow = null;

function createWindow() {
  mainWindow = new BrowserWindow({
    width: 1400,
    height: 900,
    title: 'Evobot Studio',
    webPreferences: {
      preload: path.join(__dirname, 'preload.js'),
      contextIsolation: true,
      sandbox: true,
      nodeIntegration: false,
      webSecurity: true,
      spellcheck: false,
    },
  });
  // The renderer is one local page: no navigation away and no new windows.
  mainWindow.webContents.on('will-navigate', (event) => event.preventDefault());
  mainWindow.webContents.setWindowOpenHandler(() => ({ action: 'deny' }));
  mainWindow.loadFile(INDEX_HTML);
}

/** Only our own page, in its top frame, may call the host. */
function fromOwnPage(event) {
  const frame = event.senderFrame;
  return Boolean(mainWindow) && event.sender === mainWindow.webContents &&
    frame && frame === mainWindow.webContents.mainFrame && frame.url === INDEX_URL;
}

app.whenReady().then(async () => {
  // No network at run time: everything the app shows is local.
  session.defaultSession.webRequest.onBeforeRequest((details, callback) => {
    callback({ cancel: !/^(file|devtools|blob|data):/.test(details.url) });
  });
  session.defaultSession.setPermissionRequestHandler((_wc, _permission, callback) => callback(false));

  await buildRenderer();
  const store = createProjectStore(path.join(app.getPath('documents'), 'Evobot Projects'));
  const robot = createRobotService();
  const send = (command) => mainWindow && mainWindow.webContents.send('host:event', { event: 'menu', data: command });
  // The menu speaks the renderer's UI language: built in English, rebuilt whenever the renderer says its language.
  const setMenu = (language) => Menu.setApplicationMenu(Menu.buildFromTemplate(menuTemplate(send, process.platform, language)));
  const handlers = createHandlers({
    store, examplesDir: path.join(__dirname, '..', 'examples'), shell: 'electron', version: app.getVersion(), robot, onLanguage: setMenu,
  });
  // Robot events (battery, sensors, steps, disconnects) reach the window on the same channel as menu commands.
  robot.attach((event, data) => mainWindow && mainWindow.webContents.send('host:event', { event, data }));
  // Quitting stops the motors and closes the link.
  app.on('before-quit', () => { robot.close(); });

  ipcMain.handle('host:call', async (event, method, params) => {
    if (!fromOwnPage(event)) return { error: { message: 'host: call refused (not from the app window)', code: 'forbidden', userFacing: true } };
    try {
      return { result: await dispatch(handlers, method, params) };
    } catch (err) {
      return { error: errorPayload(err) };
    }
  });

  setMenu('en');
  createWindow();
  app.on('activate', () => {
    if (BrowserWindow.getAllWindows().length === 0) createWindow();
  });
});

app.on('window-all-closed', () => {
  if (process.platform !== 'darwin') app.quit();
});
