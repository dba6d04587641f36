'use strict';
// Link-level failures. All are userFacing: the CLI prints their message and the app shows it.

class NxtLinkError extends Error {
  constructor(message, code) {
    super(message);
    this.name = 'NxtLinkError';
    this.code = code;
    this.userFacing = true;
  }
}

const timeoutError = (command, ms) =>
  new NxtLinkError(`no reply from the NXT to ${command} within ${ms} ms (is the brick on and in range?)`, 'TIMEOUT');
const closedError = (why) => new NxtLinkError(`the connection to the NXT is closed${why ? `: ${why}` : ''}`, 'CLOSED');

module.exports = { NxtLinkError, timeoutError, closedError };
