'use strict';
// The application menu as data: each item sends a command name to the renderer, which
// handles it exactly like the matching toolbar button.

/** @param {(command: string) => void} send  @param {string} platform */
function menuTemplate(send, platform) {
  const item = (label, command, accelerator) => ({ label, accelerator, click: () => send(command) });
  return [
    ...(platform === 'darwin' ? [{ role: 'appMenu' }] : []),
    {
      label: 'File',
      submenu: [
        item('New Project', 'new', 'CmdOrCtrl+N'),
        item('Open…', 'open', 'CmdOrCtrl+O'),
        item('Examples…', 'examples', 'CmdOrCtrl+Shift+E'),
        { type: 'separator' },
        item('Save', 'save', 'CmdOrCtrl+S'),
        item('Save As…', 'save-as', 'CmdOrCtrl+Shift+S'),
        item('Save Arena Picture…', 'export-png', 'CmdOrCtrl+P'),
        { type: 'separator' },
        platform === 'darwin' ? { role: 'close' } : { role: 'quit' },
      ],
    },
    { label: 'Edit', submenu: [{ role: 'undo' }, { role: 'redo' }, { type: 'separator' }, { role: 'cut' }, { role: 'copy' }, { role: 'paste' }, { role: 'selectAll' }] },
    {
      label: 'Run',
      submenu: [
        item('Run / Pause', 'run', 'F5'),
        item('Step', 'step', 'F10'),
        item('Stop', 'stop', 'Shift+F5'),
        item('Reset', 'reset', 'CmdOrCtrl+R'),
      ],
    },
    { label: 'View', submenu: [{ role: 'resetZoom' }, { role: 'zoomIn' }, { role: 'zoomOut' }, { type: 'separator' }, { role: 'togglefullscreen' }] },
  ];
}

module.exports = { menuTemplate };
