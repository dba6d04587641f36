'use strict';
// Hands a file to the user through the browser's own download (in Electron: a save dialog).
function downloadBlob(doc, blob, fileName) {
  const url = URL.createObjectURL(blob);
  const link = doc.createElement('a');
  link.href = url;
  link.download = fileName;
  doc.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/** Reads a file the user picked in an <input type=file> as text. */
function readPickedFile(file) {
  return file.text();
}

module.exports = { downloadBlob, readPickedFile };
