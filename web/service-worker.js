// SPDX-License-Identifier: MIT
// service-worker.js: the page works offline after its first visit. On install it stores every file
// of the page listed in files.json (written by build-scripts/package.sh into dist/; absent where the
// page is served from the source tree, and then nothing is stored ahead). Every request of the page
// goes to the network first, so an online visit always gets the files as served, and each answer
// is stored; without a network the stored answer is given.
const CACHE = 'samba-studio';

self.addEventListener('install', (event) => {
  event.waitUntil(
    (async () => {
      const listed = await fetch('files.json', { cache: 'no-store' });
      if (!listed.ok) return;
      const cache = await caches.open(CACHE);
      await cache.addAll(await listed.json());
    })().then(() => self.skipWaiting()),
  );
});

self.addEventListener('activate', (event) => event.waitUntil(self.clients.claim()));

self.addEventListener('fetch', (event) => {
  const { request } = event;
  if (request.method !== 'GET' || new URL(request.url).origin !== self.location.origin) return;
  event.respondWith(
    (async () => {
      const cache = await caches.open(CACHE);
      try {
        const response = await fetch(request);
        if (response.ok) await cache.put(request, response.clone());
        return response;
      } catch (error) {
        // A link's piece is in the fragment, which requests never carry: the page itself matches.
        const stored = await cache.match(request, { ignoreSearch: true });
        if (stored) return stored;
        throw error;
      }
    })(),
  );
});
