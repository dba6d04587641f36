'use strict';
// RFCOMM by Bluetooth address through the optional `bluetooth-serial-port` package (not a
// dependency: most users pair the brick and use its serial port instead).
const { NxtLinkError } = require('../errors');

function bluetoothSerialPort() {
  try {
    return require('bluetooth-serial-port');
  } catch {
    throw new NxtLinkError(
      'Bluetooth by address needs the optional package bluetooth-serial-port, which is not installed ' +
      '(npm install bluetooth-serial-port), or pair the NXT and connect to its serial port (/dev/rfcomm0, COMn)',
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
    }, () => reject(new NxtLinkError(`cannot connect to the NXT at ${address} over Bluetooth`, 'OPEN_FAILED')));
  });
}

/** Discovers nearby Bluetooth devices: resolves [{address, name}] after the inquiry. */
function discoverBluetooth() {
  const { BluetoothSerialPort } = bluetoothSerialPort();
  const bt = new BluetoothSerialPort();
  const found = [];
  return new Promise((resolve) => {
    bt.on('found', (address, name) => found.push({ address, name }));
    bt.on('finished', () => resolve(found));
    bt.inquire();
  });
}

module.exports = { openBluetoothTransport, discoverBluetooth };
