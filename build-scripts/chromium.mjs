// SPDX-License-Identifier: MIT
// chromium.mjs: Debian's Chromium (or the one CHROMIUM names) started headless by playwright-core,
// as the browser tests and the page's benchmark use it: no sandbox (the tests run as root), no GPU,
// nothing fetched in the background.
//
// Chromium's headless mode is the whole browser with its windows hidden, and each page's window
// loads the address bar's two suggestion popups (chrome://omnibox-popup.top-chrome/) in a renderer
// of their own: they took a third of the CPU time of opening the app (2.9 s against 2.0, the whole
// machine's, over five openings) and nothing here shows them. They are switched off with
// --disable-features. Chromium reads only the last --disable-features it is given, so this list
// replaces Playwright's own and carries those of its features that apply here.
import { chromium } from 'playwright-core';

const DISABLED_FEATURES = [
  'WebUIOmniboxPopup',
  'WebUIOmniboxAimPopup',
  // Playwright's own (its chromiumSwitches), as playwright-core 1.66 gives them, but those for
  // Windows, macOS and Edge.
  'AvoidUnnecessaryBeforeUnloadCheckSync',
  'DestroyProfileOnBrowserClose',
  'HttpsUpgrades',
  'HttpsFirstBalancedModeAutoEnable',
  'LensOverlay',
  'MediaRouter',
  'PaintHolding',
  'SuppressFullscreenFromUnfocusedView',
  'ThirdPartyStoragePartitioning',
  'AvoidCorsURLLoaderRestartOnRedirect',
  'OptimizationHints',
  'NetworkTimeServiceQuerying',
  'AimEnabled',
  'PreconnectToSearch',
];

const ARGS = [
  '--no-sandbox',
  '--disable-gpu',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  `--disable-features=${DISABLED_FEATURES.join(',')}`,
];

// args: more of Chromium's command-line flags (not --disable-features, which would replace the list above).
export const launchChromium = (args = []) =>
  chromium.launch({ executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', args: [...ARGS, ...args] });
