// Assembles build/web/index.html from web/index.html: inlines uPlot (from the npm install of
// scripts/build-web.sh), the page's CSS and script, and the shipped scenarios (every
// scenarios/*.yaml that is a scenario, i.e. has a top-level `arm:`), so that the page is one file
// beside flexarm.js and needs nothing else.
//   node web/build-page.mjs ROOT UPLOT_DIST OUTPUT_DIR
import {readFileSync, readdirSync, writeFileSync, mkdirSync} from 'node:fs';
import {join} from 'node:path';

const [root, uplotDist, output] = process.argv.slice(2);
if (!root || !uplotDist || !output) {
  console.error('usage: node web/build-page.mjs ROOT UPLOT_DIST OUTPUT_DIR');
  process.exit(2);
}
const read = (path) => readFileSync(path, 'utf8');

const scenarios = readdirSync(join(root, 'scenarios'))
  .filter((name) => name.endsWith('.yaml'))
  .sort()
  .map((name) => ({name, text: read(join(root, 'scenarios', name))}))
  .filter((scenario) => /^arm:/m.test(scenario.text));

// Text inside <script> and <style> must not close its element early.
const inScript = (text) => text.replace(/<\/(script)/gi, '<\\/$1');
const parts = {
  '/*@UPLOT_CSS@*/': read(join(uplotDist, 'uPlot.min.css')),
  '/*@PAGE_CSS@*/': read(join(root, 'web', 'page.css')),
  '/*@SCENARIOS@*/': inScript(JSON.stringify(scenarios)),
  '/*@UPLOT_JS@*/': inScript(read(join(uplotDist, 'uPlot.iife.min.js'))),
  '/*@PAGE_JS@*/': inScript(read(join(root, 'web', 'page.js'))),
};
let page = read(join(root, 'web', 'index.html'));
for (const [marker, text] of Object.entries(parts)) {
  if (!page.includes(marker)) {
    console.error(`build-page: web/index.html has no ${marker}`);
    process.exit(1);
  }
  // A function, so that "$&" and the like in the text are not replacement patterns.
  page = page.replace(marker, () => text);
}
mkdirSync(output, {recursive: true});
writeFileSync(join(output, 'index.html'), page);
console.log(`build-page: ${join(output, 'index.html')} (${page.length} bytes, ${scenarios.length} scenarios)`);
