'use strict';
// Child process of discoverBluetooth(): one Bluetooth inquiry, printed as JSON [{address, name}].
// Kept apart because the native module can crash the whole process where there is no adapter.
const { BluetoothSerialPort } = require('bluetooth-serial-port');

const bt = new BluetoothSerialPort();
const found = [];
bt.on('found', (address, name) => found.push({ address, name }));
bt.on('failure', (err) => {
  process.stderr.write(`${(err && err.message) || err}\n`);
  process.exit(1);
});
bt.on('finished', () => process.stdout.write(JSON.stringify(found)));
bt.inquire();
