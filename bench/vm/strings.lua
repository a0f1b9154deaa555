-- strings: a byte-string kernel: fill a buffer, hash it, count mirrored bytes,
-- copy it, compare it. L = buffer length, N = rounds.
local N = tonumber(arg and arg[1]) or 300
local L = 4096

local function kernel(n)
    local buf, cpy = {}, {}
    local h, same, eq = 5381, 0, 0
    for k = 0, n - 1 do
        for i = 0, L - 1 do
            buf[i] = 97 + (i * k + k) % 26
        end
        for i = 0, L - 1 do
            h = (h * 33 + buf[i]) & 0xffffffff
        end
        for i = 0, L // 2 - 1 do
            if buf[i] == buf[L - 1 - i] then
                same = same + 1
            end
        end
        for i = 0, L - 1 do
            cpy[i] = buf[L - 1 - i]
        end
        local i = 0
        while i < L and cpy[i] == buf[L - 1 - i] do
            i = i + 1
        end
        if i == L then
            eq = eq + 1
        end
    end
    return string.format("%d %d %d", h, same, eq)
end

local t = os.clock()
local r = kernel(N)
local dt = os.clock() - t
print(r)
print(dt)
