'use strict';
// Errors about the user's input to the evolver (a grammar, a genome, a setting). They carry
// `userFacing: true` so the CLI and the app print the message instead of a stack trace.

class GrammarError extends Error {
  /** @param {string} message @param {{source?:string, line?:number, col?:number}} where */
  constructor(message, { source, line, col } = {}) {
    const prefix = [source, line !== undefined ? `line ${line}, col ${col}` : null].filter(Boolean).join(': ');
    super(prefix ? `${prefix}: ${message}` : message);
    this.name = 'GrammarError';
    this.userFacing = true;
    this.source = source;
    this.line = line;
    this.col = col;
    this.reason = message;
  }
}

class SettingsError extends Error {
  /** @param {string} parameter the setting's name as the user wrote it @param {string} message */
  constructor(parameter, message) {
    super(`${parameter}: ${message}`);
    this.name = 'SettingsError';
    this.userFacing = true;
    this.parameter = parameter;
  }
}

module.exports = { GrammarError, SettingsError };
