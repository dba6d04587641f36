'use strict';
// Blockly writes its CSS into <style> elements, which a Content Security Policy without
// 'unsafe-inline' refuses (app/csp.js). Before Blockly is injected, the document head learns to
// turn a <style> it is given into a <link rel="stylesheet"> to a blob of the same text, in the
// same place (so the cascade order is unchanged): the policy allows `style-src 'self' blob:`, and
// only this page's own scripts can make its blob: URLs.

/** The <link> that stands for a <style> element (or the node itself when it is not one). */
function linkFor(doc, node) {
  if (!node || node.nodeName !== 'STYLE') return node;
  const link = doc.createElement('link');
  link.rel = 'stylesheet';
  if (node.id) link.id = node.id;
  const url = doc.defaultView.URL.createObjectURL(new doc.defaultView.Blob([node.textContent], { type: 'text/css' }));
  link.href = url;
  link.addEventListener('load', () => doc.defaultView.URL.revokeObjectURL(url), { once: true });
  return link;
}

/** Makes `doc.head` accept <style> elements as blob-backed <link>s. Returns the head. */
function styleElementsAsLinks(doc = document) {
  const head = doc.head;
  for (const method of ['append', 'prepend']) {
    const original = head[method].bind(head);
    head[method] = (...nodes) => original(...nodes.map((n) => linkFor(doc, n)));
  }
  const appendChild = head.appendChild.bind(head);
  head.appendChild = (node) => appendChild(linkFor(doc, node));
  const insertBefore = head.insertBefore.bind(head);
  head.insertBefore = (node, before) => insertBefore(linkFor(doc, node), before);
  return head;
}

module.exports = { styleElementsAsLinks, linkFor };
