'use strict';
// Why a file could not be read, in a reader's words rather than Node's error codes. Pure (it
// only reads err.code), so the CLI's readers of programs, arenas and grammars share it.
const WORDS = {
  ENOENT: 'no such file',
  EISDIR: 'it is a folder, not a file',
  EACCES: 'permission denied',
  EPERM: 'permission denied',
  ENOTDIR: 'a part of the path is not a folder',
  ENAMETOOLONG: 'the path is too long',
  ELOOP: 'too many symbolic links in the path',
  ENOSPC: 'the disk is full',
  EDQUOT: 'the disk quota is used up',
  EROFS: 'the folder is read-only',
};

function fileProblem(err) {
  return (err && WORDS[err.code]) || (err && err.message) || String(err);
}

module.exports = { fileProblem };
