// share.js: a choreography as a URL fragment, "#c=" + base64url(deflate-raw(JSON text)), with the
// browser's own CompressionStream and Uint8Array base64 methods. Decoding is bounded: the text may
// decompress to at most MAX_TEXT_BYTES, and the caller validates it with the core before use.
import { MAX_TEXT_BYTES, SambaError } from './samba.js';

const PREFIX = '#c=';

// A deflated 1 MiB choreography is far smaller than this; a longer fragment is refused undecoded.
const MAX_FRAGMENT_CHARS = 2 * MAX_TEXT_BYTES;

export async function encodeFragment(choreography) {
  const bytes = new TextEncoder().encode(JSON.stringify(choreography));
  const stream = new Blob([bytes]).stream().pipeThrough(new CompressionStream('deflate-raw'));
  const compressed = new Uint8Array(await new Response(stream).arrayBuffer());
  return PREFIX + compressed.toBase64({ alphabet: 'base64url', omitPadding: true });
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
    compressed = Uint8Array.fromBase64(encoded, { alphabet: 'base64url', lastChunkHandling: 'loose' });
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
