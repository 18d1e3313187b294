"""The sctc language server (``sctc lsp``): the compiler's diagnostics, hover, definitions,
completion, symbols and formatting in any LSP editor. Needs the ``lsp`` extra (pygls)."""
