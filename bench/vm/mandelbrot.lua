-- mandelbrot: the Benchmarks Game's Mandelbrot set (same loops and bitmap hash as mandelbrot.c).
local N = tonumber(arg and arg[1]) or 400

local function mandelbrot(w, h)
    local inside, bits, bit, hash = 0, 0, 0, 5381
    for y = 0, h - 1 do
        local ci = 2.0 * y / h - 1.0
        for x = 0, w - 1 do
            local cr = 2.0 * x / w - 1.5
            local zr, zi, tr, ti = 0.0, 0.0, 0.0, 0.0
            local i = 0
            while i < 50 and tr + ti <= 4.0 do
                zi = 2.0 * zr * zi + ci
                zr = tr - ti + cr
                tr = zr * zr
                ti = zi * zi
                i = i + 1
            end
            bits = bits << 1
            if tr + ti <= 4.0 then
                bits = bits | 1
                inside = inside + 1
            end
            bit = bit + 1
            if bit == 8 or x == w - 1 then
                hash = (hash * 33 + bits) & 0xffffffff
                bits = 0
                bit = 0
            end
        end
    end
    return inside, hash
end

local t0 = os.clock()
local inside, hash = mandelbrot(N, N)
local dt = os.clock() - t0
print(inside .. " " .. hash)
print(dt)
