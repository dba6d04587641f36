'use strict';
// The colour sensor's RGB channels travel as 10-bit ADC counts (SensorRaw in the Input IOMap, §5);
// the language and the robot profile speak 0–255 RGB. Both sides of the link convert with these.

function rgbToAdc(v) {
  return Math.max(0, Math.min(1023, Math.round((v * 1023) / 255)));
}

function adcToRgb(v) {
  return Math.max(0, Math.min(255, Math.round((v * 255) / 1023)));
}

module.exports = { rgbToAdc, adcToRgb };
