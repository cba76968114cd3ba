-- tests/arch/layers.lua -- checks the layering rules of ARCHITECTURE.md on
-- the source tree: which folders a C file may include from, that no
-- choreographer includes another one or navigation, and the one-way order of
-- the Lua modules. Prints each broken rule with file:line and exits 1 when
-- there is one; run as `lua5.4 tests/arch/layers.lua SOURCE_ROOT`.
local root = arg[1] or "."

-- C: the runtime folders each may include from (system headers aside).
local may_include = {
  core = { core = true },
  anim = { core = true, anim = true, io = true },
  nav = { core = true, nav = true },
  io = { core = true, io = true },
  world = { core = true, anim = true, nav = true, io = true, world = true },
  render = { core = true, anim = true, nav = true, io = true, world = true, render = true },
}
local lua_headers = { ["lua.h"] = true, ["lauxlib.h"] = true, ["lualib.h"] = true, ["luaconf.h"] = true }

local problems = {}
local function problem(file, line, text) problems[#problems + 1] = ("%s:%d: %s"):format(file, line, text) end

local function files_under(dir, pattern)
  local list = {}
  local p = io.popen(('find "%s" -type f | sort'):format(root .. "/" .. dir))
  for f in p:lines() do if f:match(pattern) then list[#list + 1] = f end end
  p:close()
  return list
end

local function relative(path) return path:sub(#root + 2) end

local checked = 0
for _, path in ipairs(files_under("runtime", "%.[ch]p?p?$")) do
  local rel = relative(path)
  local layer = rel:match("^runtime/([^/]+)/")
  local allowed = layer and may_include[layer]
  local choreographer = rel:match("^runtime/anim/choreographers/adapt_([%w_]+)%.[ch]$")
  if allowed then
    checked = checked + 1
    local n = 0
    for line in io.lines(path) do
      n = n + 1
      local quoted = line:match('^%s*#%s*include%s+"([^"]+)"')
      local angled = line:match('^%s*#%s*include%s+<([^>]+)>')
      local header = quoted or angled
      if header then
        if lua_headers[header] and layer ~= "render" then problem(rel, n, "includes a Lua header: only bindings/ talks to Lua") end
        if lua_headers[header] and layer == "render" then problem(rel, n, "includes a Lua header: render/ is a leaf library") end
        local from = quoted and header:match("^([%w_]+)/")
        if from and may_include[from] and not allowed[from] then
          problem(rel, n, ('%s/ may not include %s'):format(layer, header))
        end
        if choreographer and quoted then
          local other = header:match("^anim/choreographers/adapt_([%w_]+)%.h$")
          if other and other ~= choreographer then problem(rel, n, "a choreographer includes another one (" .. header .. ")") end
          if from == "nav" then problem(rel, n, "a choreographer includes navigation (" .. header .. "): choreographers see only the root") end
          if from == "world" then problem(rel, n, "a choreographer includes the world (" .. header .. ")") end
        end
        if layer == "world" and quoted and header:match("^anim/choreographers/") then
          problem(rel, n, "the world includes a choreographer (" .. header .. "): it talks to nodes through messages")
        end
      end
    end
  end
end

-- bindings/: Lua and the core, never the renderer (require "adapt" loads no GL)
for _, path in ipairs(files_under("bindings", "%.[ch]$")) do
  local n = 0
  for line in io.lines(path) do
    n = n + 1
    local header = line:match('^%s*#%s*include%s+"([^"]+)"')
    if header and header:match("^render/") then problem(relative(path), n, "bindings include the renderer (" .. header .. ")") end
  end
end

-- Lua: a module may require only modules of a lower rank.
local rank = { ["adapt.core"] = 0, ["adapt.bt"] = 1, ["adapt.reload"] = 1, ["adapt.actor"] = 2, ["adapt.event"] = 2,
               ["adapt.behavior"] = 3, ["adapt.objects"] = 4, ["adapt.bml"] = 5, ["adapt.inspect"] = 6, ["adapt"] = 7,
               ["adapt.testing"] = 8 }
for _, path in ipairs(files_under("lua/adapt", "%.lua$")) do
  local name = "adapt." .. path:match("([%w_]+)%.lua$")
  if name == "adapt.init" then name = "adapt" end
  local mine = rank[name]
  if not mine then problem(relative(path), 1, name .. " has no rank in tests/arch/layers.lua") end
  local n = 0
  for line in io.lines(path) do
    n = n + 1
    if line:match("^%s*%-%-") then goto next end -- comments show examples
    for dep in line:gmatch('require%s*%(?%s*["\']([%w_.]+)["\']') do
      if rank[dep] and mine and rank[dep] >= mine then
        problem(relative(path), n, ("%s requires %s, which is not below it"):format(name, dep))
      end
    end
    ::next::
  end
end

if checked == 0 then problem("runtime", 0, "no runtime files found under " .. root) end
for _, p in ipairs(problems) do io.stderr:write(p, "\n") end
print(("layers: %d runtime files checked, %d problems"):format(checked, #problems))
os.exit(#problems == 0 and 0 or 1)
