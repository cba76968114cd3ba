--- Hot reload: modules a scene loaded with `require` from files (events/,
-- scripts/, lua/, or next to the scene) are watched and reloaded between
-- steps when they change (inotify on Linux, noticed at the next step; else
-- polled every 50 ms of wall time), on demand with
-- `adapt.reload(name)` (no name: every changed module), or with key R in the
-- window.
--
-- What a reload does:
--   * the file is loaded and run again; a syntax error or a top level that
--     raises keeps the previous version, reports file:line on stderr and in
--     `adapt.reload_status().error`, until the next good load;
--   * an event definition (adapt.event) is updated in place, so every
--     reference to it -- and the next instantiation -- gets the new tree;
--     running instances are terminated gracefully and restarted with the same
--     cast and parameters, unless the event says `on_reload = "finish"`;
--   * a module returning a personal tree function: characters whose personal
--     tree it is restart it with the new function at the next tick;
--   * the world (positions, props, sitting, smart-object state) is untouched;
--   * a watched file that is deleted (or becomes something other than a
--     regular file, such as a FIFO, which reading would block on) is reported
--     once on stderr and in `adapt.reload_status().error`; the loaded version
--     stays, and the file is picked up again when it comes back.
-- The scene script itself is not re-run (it would spawn its cast again).
-- @module adapt.reload
local core = require "adapt.core"

local reload = {}

local watched = {}      -- name -> { file =, stamp = }
local inotify = core.watcher() -- nil: poll the files' stamps instead
local order = {}        -- names, in load order
local listeners = {}    -- fn(name, old, new)
local status = { error = nil, reloads = 0, last = nil }
local next_poll = 0

reload.interval = 0.05

local function is_watchable(file)
  return not (file:match("^/usr/") or file:match("^/etc/"))
end

-- Wraps the Lua-file searcher so every module found in a file is remembered.
local lua_searcher = package.searchers[2]
package.searchers[2] = function(name)
  local loader, file = lua_searcher(name)
  -- the runtime's own modules (adapt.*) are not reloaded: their state is the scene's
  if type(loader) == "function" and type(file) == "string" and is_watchable(file) and not watched[name]
     and name ~= "adapt" and not name:match("^adapt%.") then
    watched[name] = { file = file, stamp = core.file_stamp(file) }
    order[#order + 1] = name
    if inotify then inotify:add(file:match("^(.*)/[^/]*$") or ".") end
  end
  return loader, file
end

--- Calls fn(name, old_value, new_value) after each successful reload.
function reload.on_reload(fn) listeners[#listeners + 1] = fn end

--- { error = the last failure or nil, reloads = count, last = name }
function reload.status() return status end

--- The watched modules and their files.
function reload.watched()
  local out = {}
  for _, name in ipairs(order) do out[name] = watched[name].file end
  return out
end

local function fail(name, message)
  status.error = message
  io.stderr:write(("adapt: reloading '%s' failed, keeping the previous version: %s\n"):format(name, message))
  return nil, message
end

--- Reloads one module now; true, or nil and the error (the old version stays).
function reload.module(name)
  local w = watched[name]
  if not w then return nil, ("'%s' is not a module this scene loaded from a file"):format(tostring(name)) end
  local stamp, why = core.file_stamp(w.file)
  if not stamp then return fail(name, w.file .. ": " .. (why == "missing" and "the file is gone" or why)) end
  w.stamp = stamp
  local chunk, err = loadfile(w.file)
  if not chunk then return fail(name, err) end
  local ok, value = pcall(chunk, name, w.file)
  if not ok then return fail(name, value) end
  if value == nil then value = true end
  local old = package.loaded[name]
  -- events (and other definitions of one kind) are updated in place
  if type(old) == "table" and type(value) == "table" and getmetatable(old) ~= nil and getmetatable(old) == getmetatable(value) then
    for k in pairs(old) do if value[k] == nil then old[k] = nil end end
    for k, v in pairs(value) do old[k] = v end
    value = old
  end
  package.loaded[name] = value
  status.error, status.reloads, status.last = nil, status.reloads + 1, name
  for _, fn in ipairs(listeners) do
    local okl, e = pcall(fn, name, old, value)
    if not okl then io.stderr:write("adapt: a reload listener failed: " .. tostring(e) .. "\n") end
  end
  return true
end

--- Reloads every module whose file changed since it was loaded; returns how many.
function reload.changed()
  local n = 0
  for _, name in ipairs(order) do
    local w = watched[name]
    local stamp, why = core.file_stamp(w.file)
    if not stamp then
      if w.stamp then -- once, until the file is back
        w.stamp = nil
        fail(name, w.file .. ": " .. (why == "missing" and "the file was deleted" or why))
      end
    elseif stamp ~= w.stamp then
      if reload.module(name) then n = n + 1 end
      w.stamp = stamp -- a broken file is not retried until it changes again
    end
  end
  return n
end

--- Reloads every watched module (key R); returns how many loaded cleanly.
function reload.all()
  local n = 0
  for _, name in ipairs(order) do
    if reload.module(name) then n = n + 1 end
  end
  return n
end

--- Called between steps. With inotify, a changed file is reloaded at the next
-- step; without it the files are checked every reload.interval seconds.
function reload.poll()
  if inotify then
    if not inotify:changed() then return 0 end
    return reload.changed() -- stamps decide which modules really changed
  end
  local now = core.wall_clock()
  if now < next_poll then return 0 end
  next_poll = now + reload.interval
  return reload.changed()
end

--- The watched module a file belongs to, if any (its name), and whether
-- `value` is that module's own value (what a reload replaces).
function reload.module_of_file(file)
  for _, name in ipairs(order) do if watched[name].file == file then return name end end
end
function reload.is_module_value(value)
  for _, name in ipairs(order) do if package.loaded[name] == value then return true end end
  return false
end

--- "inotify" or "polling": how changes are noticed.
function reload.method() return inotify and "inotify" or "polling" end

return reload
