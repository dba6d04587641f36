'use strict';
// Whether socat (the pty pair maker) is installed here.
const { execFileSync } = require('child_process');

function haveSocat() {
  try {
    execFileSync('socat', ['-V'], { stdio: 'ignore' });
    return true;
  } catch {
    return false;
  }
}
module.exports = { haveSocat };
