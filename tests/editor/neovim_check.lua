-- Run by tests/editor/neovim_run after docs/editors.md's snippet, in a headless Neovim that
-- opened a standard-library program: once the snippet's client is attached, a line of the
-- buffer is broken (a move's speed in degrees) and the server's diagnostic is waited for.
-- Writes what it saw to $WELDC_NVIM_RESULT and quits.
local result = {}
local function finish()
  local f = assert(io.open(os.getenv("WELDC_NVIM_RESULT"), "w"))
  f:write(table.concat(result, "\n") .. "\n")
  f:close()
  vim.cmd("qall!")
end

local buf = vim.api.nvim_get_current_buf()
table.insert(result, "filetype " .. vim.bo[buf].filetype)
local attached = vim.wait(20000, function() return next(vim.lsp.buf_get_clients(buf)) ~= nil end, 50)
table.insert(result, "attached " .. tostring(attached))
if not attached then return finish() end

-- The first `movel ... mm/s` line, its speed in degrees: E0302.
local lines = vim.api.nvim_buf_get_lines(buf, 0, -1, false)
for n, line in ipairs(lines) do
  if line:match("^%s*movel .* mm/s$") then
    vim.api.nvim_buf_set_lines(buf, n - 1, n, false, { (line:gsub("mm/s$", "deg")) })
    table.insert(result, "broke line " .. n)
    break
  end
end
local arrived = vim.wait(20000, function() return #vim.diagnostic.get(buf) > 0 end, 50)
table.insert(result, "diagnostics " .. tostring(arrived))
for _, d in ipairs(vim.diagnostic.get(buf)) do
  table.insert(result, string.format("%d:%d %s %s", d.lnum + 1, d.col + 1, tostring(d.code), d.message))
end
finish()
