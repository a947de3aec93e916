// What an editor shows for one file: opens it in clangd over the language server protocol and prints each
// diagnostic clangd publishes, notes included, as the editor's problem list and hover show them:
//   E[lsp] [code] Line N: message
//   <notes, one per line, as clangd folds them into the message>
// `clangd --check` logs only each diagnostic's first line, which for a failed constant evaluation is always
// "static_assert expression is not an integral constant expression"; the notes are where the DSL names the
// property, the classes and the parameter, so the compile-fail tests read them here.
// Usage: node clangd_diagnostics.mjs CLANGD FILE   (flags from compile_flags.txt next to FILE)
import { spawn } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { pathToFileURL } from 'node:url';

const [clangdPath, file] = process.argv.slice(2);
const uri = pathToFileURL(file).href;
const clangd = spawn(clangdPath, ['--log=error'], { stdio: ['pipe', 'pipe', 'inherit'] });
const send = (message) => {
  const body = JSON.stringify({ jsonrpc: '2.0', ...message });
  clangd.stdin.write(`Content-Length: ${Buffer.byteLength(body)}\r\n\r\n${body}`);
};
const fail = (why) => {
  console.error(`clangd_diagnostics: ${why}`);
  clangd.kill();
  process.exit(2);
};
const timer = setTimeout(() => fail(`no diagnostics for ${file} within 120 s`), 120000);

let pending = Buffer.alloc(0);
clangd.stdout.on('data', (chunk) => {
  pending = Buffer.concat([pending, chunk]);
  for (;;) {
    const head = pending.indexOf('\r\n\r\n');
    if (head < 0) return;
    const length = Number(/Content-Length: (\d+)/i.exec(pending.subarray(0, head).toString())?.[1]);
    if (!Number.isFinite(length)) fail('a message without Content-Length');
    if (pending.length < head + 4 + length) return;
    const message = JSON.parse(pending.subarray(head + 4, head + 4 + length).toString());
    pending = pending.subarray(head + 4 + length);
    receive(message);
  }
});
clangd.on('exit', (code) => {
  if (code !== 0 && code !== null) fail(`clangd exited with ${code}`);
});

function receive(message) {
  if (message.id === 1) {
    send({ method: 'initialized', params: {} });
    send({
      method: 'textDocument/didOpen',
      params: { textDocument: { uri, languageId: 'cpp', version: 1, text: readFileSync(file, 'utf8') } },
    });
  } else if (message.method === 'textDocument/publishDiagnostics' && message.params.uri === uri) {
    for (const d of message.params.diagnostics) {
      const severity = d.severity === 1 ? 'E' : d.severity === 2 ? 'W' : 'I';
      console.log(`${severity}[lsp] [${d.code ?? ''}] Line ${d.range.start.line + 1}: ${d.message}`);
    }
    clearTimeout(timer);
    send({ id: 2, method: 'shutdown', params: null });
  } else if (message.id === 2) {
    send({ method: 'exit', params: null });
  }
}

send({ id: 1, method: 'initialize', params: { processId: process.pid, rootUri: null, capabilities: {} } });
