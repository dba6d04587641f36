'use strict';
// The serial-port transport (Node): a paired NXT appears as a serial port on every OS
// (/dev/rfcomm0, COMn, /dev/tty.NXT-DevB); the emulator's pty is one too.
const { NxtLinkError } = require('../errors');
const { createCloseSignal } = require('./close-signal');

function serialport() {
  return require('serialport');
}

/** Opens a serial device as a link transport. */
function openSerialTransport(path, { baudRate = 115200 } = {}) {
  const { SerialPort } = serialport();
  return new Promise((resolve, reject) => {
    const port = new SerialPort({ path, baudRate, autoOpen: false });
    port.open((err) => {
      if (err) {
        reject(new NxtLinkError(`cannot open serial port ${path}: ${err.message}`, 'OPEN_FAILED'));
        return;
      }
      const signal = createCloseSignal();
      const notifyClosed = signal.notify;
      port.on('close', (e) => notifyClosed(e && e.disconnected ? `${path} went away` : `${path} closed`));
      port.on('error', (e) => notifyClosed(`${path}: ${e.message}`));
      resolve({
        path,
        write: (bytes) => new Promise((res, rej) => {
          // serialport holds a write to a closed port until it opens again (never, once the device
          // went away): fail it at once instead, so the link closes now, not at its write timeout.
          if (!port.isOpen) {
            rej(new NxtLinkError(`write to ${path} failed: the port is closed`, 'WRITE_FAILED'));
            return;
          }
          port.write(Buffer.from(bytes), (e) => (e ? rej(new NxtLinkError(`write to ${path} failed: ${e.message}`, 'WRITE_FAILED')) : res()));
        }),
        onData: (fn) => port.on('data', (chunk) => fn(new Uint8Array(chunk))),
        onClose: signal.onClose,
        close: () => new Promise((res) => {
          if (!port.isOpen) { notifyClosed(`${path} closed`); res(); return; }
          port.close(() => { notifyClosed(`${path} closed`); res(); });
        }),
      });
    });
  });
}

/** Serial ports the OS knows ({path, manufacturer, pnpId}); needs udevadm on Linux. */
async function listSerialPorts() {
  const { SerialPort } = serialport();
  try {
    return (await SerialPort.list()).map((p) => ({ path: p.path, manufacturer: p.manufacturer || null, pnpId: p.pnpId || null }));
  } catch (err) {
    throw new NxtLinkError(`cannot list serial ports: ${err.message} (on Linux this needs udevadm, package udev)`, 'LIST_FAILED');
  }
}

module.exports = { openSerialTransport, listSerialPorts };
