'use strict';
// Which device paths robot.connect may open: serial ports (by their usual names on Linux, macOS
// and Windows, symlinks such as /dev/serial/by-id/... judged by what they point to) and the
// emulated bricks this machine runs (their registered pty paths). Anything else (a disk, a
// file, /dev/mem) is refused before it is opened, whoever asks.
const fs = require('fs');
const path = require('path');

const SERIAL = [
  /^\/dev\/tty[A-Za-z0-9._-]+$/, // Linux ttyS0, ttyUSB0, ttyACM0; macOS tty.* (not /dev/tty, the host's own terminal)
  /^\/dev\/cu\.[A-Za-z0-9._-]+$/, // macOS call-out devices
  /^\/dev\/rfcomm\d+$/, // Linux Bluetooth serial
  /^(\\\\\.\\)?COM\d{1,3}$/i, // Windows
];

const looksSerial = (p) => SERIAL.some((re) => re.test(p));

/**
 * @param {string} device as the user gave it
 * @param {string[]} emulated the registered emulators' paths
 * @returns {boolean}
 */
function isAllowedDevicePath(device, emulated) {
  if (typeof device !== 'string' || device.length > 200) return false;
  if (emulated.includes(device)) return true;
  if (/^(\\\\\.\\)?COM\d{1,3}$/i.test(device)) return true;
  if (!path.isAbsolute(device) || device.split(/[\\/]/).includes('..')) return false;
  let real = device;
  try {
    real = fs.realpathSync(device);
  } catch {
    // not there (yet): judged by its name; opening it will say it is missing
  }
  // A serial name that is a symlink to something else is not a serial port; /dev/serial/by-id/...
  // names are symlinks by design and count when they point at one.
  return looksSerial(real) && (looksSerial(device) || device.startsWith('/dev/serial/'));
}

module.exports = { isAllowedDevicePath };
