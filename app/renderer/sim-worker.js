'use strict';
// Web Worker entry: the simulator service behind postMessage.
const { handleSimMessage } = require('./sim-service');

self.onmessage = (event) => {
  self.postMessage(handleSimMessage(event.data));
};
