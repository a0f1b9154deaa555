-- fib: recursive calls (call/return cost). Prints the checksum, then the kernel time.
local N = tonumber(arg and arg[1]) or 30

local function fib(n)
    if n < 2 then
        return n
    end
    return fib(n - 1) + fib(n - 2)
end

local t = os.clock()
local r = fib(N)
local dt = os.clock() - t
print(r)
print(dt)
