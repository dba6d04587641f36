'use strict';
// RFCOMM by Bluetooth address through `bluetooth-serial-port`, an optional dependency: it is a
// native module that needs the system's libbluetooth (Linux: apt-get install libbluetooth3), and
// most users pair the brick and use its serial port instead.
const { NxtLinkError } = require('../errors');

function bluetoothSerialPort() {
  try {
    return require('bluetooth-serial-port');
  } catch (err) {
    const missing = err.code === 'MODULE_NOT_FOUND' && /bluetooth-serial-port/.test(err.message);
    throw new NxtLinkError(
      `Bluetooth by address needs the optional package bluetooth-serial-port, which ${missing
        ? 'is not installed (npm install bluetooth-serial-port)'
        : `could not load (${err.message.split('\n')[0]}; on Linux: apt-get install libbluetooth3)`}` +
      '; or pair the NXT and connect to its serial port (/dev/rfcomm0, COMn)',
      'NO_BLUETOOTH',
    );
  }
}

/** Opens RFCOMM channel 1 (§1.1) of the brick at `address` (00:16:53:xx:xx:xx). */
function openBluetoothTransport(address) {
  const { BluetoothSerialPort } = bluetoothSerialPort();
  const bt = new BluetoothSerialPort();
  return new Promise((resolve, reject) => {
    bt.connect(address, 1, () => {
      const closeListeners = [];
      bt.on('closed', () => closeListeners.forEach((fn) => fn(`${address} disconnected`)));
      resolve({
        path: address,
        write: (bytes) => new Promise((res, rej) => bt.write(Buffer.from(bytes), (e) => (e ? rej(e) : res()))),
        onData: (fn) => bt.on('data', (chunk) => fn(new Uint8Array(chunk))),
        onClose: (fn) => closeListeners.push(fn),
        close: () => bt.close(),
      });
    }, (err) => reject(new NxtLinkError(
      `cannot connect to the NXT at ${address} over Bluetooth${err && err.message ? ` (${err.message})` : ''}: is Bluetooth on, `
      + 'the NXT switched on with Bluetooth visible, and paired with this computer (PIN 1234)?',
      'OPEN_FAILED',
    )));
  });
}

/**
 * Discovers nearby Bluetooth devices: resolves [{address, name}] after the inquiry. The inquiry
 * runs in a child process: the native module crashes (SIGSEGV) on a machine without an adapter,
 * and that must not take the app down with it.
 */
function discoverBluetooth({ timeoutMs = 30000 } = {}) {
  bluetoothSerialPort(); // a clear error here if the module is missing or cannot load
  const { execFile } = require('child_process');
  const script = require('path').join(__dirname, 'bluetooth-inquiry-node.js');
  return new Promise((resolve, reject) => {
    execFile(process.execPath, [script], { timeout: timeoutMs }, (err, stdout) => {
      if (!err) {
        resolve(JSON.parse(stdout));
        return;
      }
      const why = err.killed ? `no answer within ${timeoutMs} ms` : err.signal ? `the Bluetooth library crashed (${err.signal})` : err.message.split('\n')[0];
      reject(new NxtLinkError(`Bluetooth discovery failed: ${why}. Is there a Bluetooth adapter, and is it on?`, 'DISCOVERY_FAILED'));
    });
  });
}

module.exports = { openBluetoothTransport, discoverBluetooth };
