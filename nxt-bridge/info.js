'use strict';
// What `evobot nxt info` and the panel show about a brick: name, firmware, battery, free flash.

function hexAddress(bytes) {
  return Array.from(bytes.slice(0, 6), (b) => b.toString(16).toUpperCase().padStart(2, '0')).join(':');
}

async function deviceInfo(link) {
  const d = await link.call('getDeviceInfo');
  return { name: d.name, address: hexAddress(d.address), freeFlash: d.freeFlash };
}

async function brickInfo(link) {
  const device = await deviceInfo(link);
  const fw = await link.call('getFirmwareVersion');
  const { millivolts } = await link.call('getBatteryLevel');
  return {
    ...device,
    firmware: `${fw.firmwareMajor}.${String(fw.firmwareMinor).padStart(2, '0')}`,
    protocol: `${fw.protocolMajor}.${fw.protocolMinor}`,
    batteryMv: millivolts,
  };
}

module.exports = { deviceInfo, brickInfo, hexAddress };
