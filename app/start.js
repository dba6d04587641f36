'use strict';
// `npm start`: opens the Electron app; where Electron is not installed (its binary could not be
// downloaded), says so and serves the same app to a browser instead.
const path = require('path');
const { spawn } = require('child_process');

function electronBinary() {
  try {
    // The electron package exports the path of its downloaded binary.
    const bin = require('electron');
    return typeof bin === 'string' && require('fs').existsSync(bin) ? bin : null;
  } catch {
    return null;
  }
}

const bin = electronBinary();
if (bin) {
  const child = spawn(bin, [path.join(__dirname, 'main.js')], { stdio: 'inherit' });
  child.on('exit', (code) => process.exit(code ?? 0));
} else {
  process.stdout.write('Electron is not installed here; serving the app to a browser instead (npm run web).\n');
  require('./web/server.js');
}
