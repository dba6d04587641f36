'use strict';
// The renderer's only window onto Electron: two functions, no Node, no ipcRenderer itself.
const { contextBridge, ipcRenderer } = require('electron');

contextBridge.exposeInMainWorld('evobotHost', {
  call: (method, params) => ipcRenderer.invoke('host:call', String(method), params),
  onEvent: (fn) => {
    ipcRenderer.on('host:event', (_event, message) => fn(message));
  },
});
