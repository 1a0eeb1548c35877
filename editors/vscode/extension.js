// shaderdbg's debug type for VS Code: each debug session runs `shaderdbg dap` and speaks DAP over its stdio.
'use strict';
const vscode = require('vscode');

function activate(context) {
  context.subscriptions.push(vscode.debug.registerDebugAdapterDescriptorFactory('shaderdbg', {
    createDebugAdapterDescriptor() {
      const command = vscode.workspace.getConfiguration('shaderdbg').get('command') || 'shaderdbg';
      return new vscode.DebugAdapterExecutable(command, ['dap']);
    }
  }));
  context.subscriptions.push(vscode.debug.registerDebugConfigurationProvider('shaderdbg', {
    // F5 without a launch.json: debug the open shader's centre pixel, stopping on entry
    resolveDebugConfiguration(folder, config) {
      if (!config.type && !config.request && !config.name) {
        const editor = vscode.window.activeTextEditor;
        if (!editor) {
          return undefined;
        }
        return { type: 'shaderdbg', request: 'launch', name: 'Debug this shader\'s centre pixel',
                 shader: editor.document.fileName, stopOnEntry: true };
      }
      return config;
    }
  }));
}

function deactivate() {}

module.exports = { activate, deactivate };
