// Tokenize files with the sct TextMate grammar through vscode-textmate and Oniguruma (the
// engine VS Code uses). Usage: node tokenize.js GRAMMAR FILE... ; prints JSON:
// {file: [[line, [[text, scopes...], ...]], ...]}.
const fs = require("fs");
const path = require("path");
const vsctm = require("vscode-textmate");
const oniguruma = require("vscode-oniguruma");

const wasm = fs.readFileSync(path.join(path.dirname(require.resolve("vscode-oniguruma")), "onig.wasm")).buffer;
const onigLib = oniguruma.loadWASM(wasm).then(() => ({
  createOnigScanner: (p) => new oniguruma.OnigScanner(p),
  createOnigString: (s) => new oniguruma.OnigString(s),
}));
const [grammarPath, ...files] = process.argv.slice(2);
const registry = new vsctm.Registry({
  onigLib,
  loadGrammar: async () => vsctm.parseRawGrammar(fs.readFileSync(grammarPath, "utf8"), grammarPath),
});
registry.loadGrammar("source.sct").then((grammar) => {
  const out = {};
  for (const f of files) {
    let stack = vsctm.INITIAL;
    out[f] = fs.readFileSync(f, "utf8").split("\n").map((line) => {
      const r = grammar.tokenizeLine(line, stack);
      stack = r.ruleStack;
      return [line, r.tokens.map((t) => [line.substring(t.startIndex, t.endIndex), ...t.scopes.slice(1)])];
    });
  }
  process.stdout.write(JSON.stringify(out));
});
