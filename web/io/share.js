// SPDX-License-Identifier: MIT
// share.js: a choreography as a URL fragment, "#c=" + base64url(deflate-raw(JSON text)), with the
// browser's own CompressionStream and Uint8Array base64 methods (Chromium 140, Firefox 133, Safari
// 18.2 on); where those are missing, with btoa and atob, which give the same text and bytes.
// Decoding is bounded: the text may decompress to at most MAX_TEXT_BYTES, and the caller validates
// it with the core before use.
import { MAX_TEXT_BYTES, SambaError } from '../solver/samba.js';

const PREFIX = '#c=';

// A deflated choreography of MAX_TEXT_BYTES is far smaller than this; a longer fragment is refused
// undecoded.
const MAX_FRAGMENT_CHARS = 2 * MAX_TEXT_BYTES;

// base64url without padding.
function toBase64Url(bytes) {
  if (typeof bytes.toBase64 === 'function') return bytes.toBase64({ alphabet: 'base64url', omitPadding: true });
  // btoa takes a string of byte values; built in pieces so no argument list grows too long.
  let binary = '';
  for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

// The bytes of base64url text, padded or not; throws on any other text.
function fromBase64Url(text) {
  if (typeof Uint8Array.fromBase64 === 'function') return Uint8Array.fromBase64(text, { alphabet: 'base64url', lastChunkHandling: 'loose' });
  if (!/^[A-Za-z0-9_-]*={0,2}$/.test(text)) throw new SyntaxError('not base64url');
  const binary = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
  return Uint8Array.from(binary, (character) => character.charCodeAt(0));
}

export function encodeFragment(choreography) {
  return encodeText(JSON.stringify(choreography));
}

// The fragment of a choreography's JSON text (encodeFragment's, from the text).
export async function encodeText(text) {
  const bytes = new TextEncoder().encode(text);
  const stream = new Blob([bytes]).stream().pipeThrough(new CompressionStream('deflate-raw'));
  const compressed = new Uint8Array(await new Response(stream).arrayBuffer());
  return PREFIX + toBase64Url(compressed);
}

export function hasChoreography(fragment) {
  return fragment.startsWith(PREFIX);
}

// The JSON text carried by a fragment made by encodeFragment; throws SambaError when the fragment is
// damaged, truncated or decompresses past the size limit.
export async function decodeFragment(fragment) {
  if (!hasChoreography(fragment)) throw new SambaError('the link carries no choreography');
  const encoded = fragment.slice(PREFIX.length);
  if (encoded.length > MAX_FRAGMENT_CHARS) throw new SambaError('the link is too long');
  let compressed;
  try {
    compressed = fromBase64Url(encoded);
  } catch {
    throw new SambaError('the link is damaged: it is not base64url text');
  }
  const reader = new Blob([compressed]).stream().pipeThrough(new DecompressionStream('deflate-raw')).getReader();
  const chunks = [];
  let size = 0;
  try {
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      size += value.length;
      if (size > MAX_TEXT_BYTES) {
        await reader.cancel();
        throw new SambaError(`the link's choreography is larger than ${MAX_TEXT_BYTES / 1024 / 1024} MiB`);
      }
      chunks.push(value);
    }
  } catch (error) {
    if (error instanceof SambaError) throw error;
    throw new SambaError('the link is damaged or truncated: it does not decompress');
  }
  try {
    return new TextDecoder('utf-8', { fatal: true }).decode(await new Blob(chunks).arrayBuffer());
  } catch {
    throw new SambaError('the link is damaged: its text is not UTF-8');
  }
}
