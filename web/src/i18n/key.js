// A message's key in the shipped catalogue: its English template (the id, as in gettext) hashed
// with 32-bit FNV-1a over its UTF-16 code units, in base 36. The catalogue the page fetches is
// keyed by it instead of by the English text, which was a third of the Korean download
// (web/vite.config.js makes it from web/src/i18n/ko.json, which translators edit; the build fails
// if two ids share a key). The core computes the same key (crate/src/messages/sentence.rs,
// message_key) for the catalogue the page hands it to copy a derivation in Korean.
export function messageKey(id) {
  let h = 0x811c9dc5;
  for (let i = 0; i < id.length; i++) {
    h ^= id.charCodeAt(i);
    h = Math.imul(h, 0x01000193);
  }
  return (h >>> 0).toString(36);
}
