'use strict';
// The error a bad arena file raises: it names the file and the JSON path of the field, so the
// CLI and the app can show one clear line instead of a stack trace.

class ArenaError extends Error {
  /**
   * @param {string} fileName  where the arena came from (a path or a built-in name)
   * @param {string} path      JSON path of the offending field ('' for the document itself)
   * @param {string} problem   what was expected and what was found
   */
  constructor(fileName, path, problem) {
    super(`${fileName}: ${path ? path + ': ' : ''}${problem}`);
    this.name = 'ArenaError';
    this.userFacing = true;
    this.file = fileName;
    this.path = path;
    this.problem = problem;
  }
}

module.exports = { ArenaError };
