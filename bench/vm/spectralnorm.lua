-- spectralnorm: the Benchmarks Game's spectral norm (same loops as spectralnorm.c).
local N = tonumber(arg and arg[1]) or 300

local function a(i, j)
    local ij = i + j
    return 1.0 / (ij * (ij + 1) // 2 + i + 1)
end

local function mul_av(n, v, av)
    for i = 0, n - 1 do
        local s = 0.0
        for j = 0, n - 1 do
            s = s + a(i, j) * v[j]
        end
        av[i] = s
    end
end

local function mul_atv(n, v, atv)
    for i = 0, n - 1 do
        local s = 0.0
        for j = 0, n - 1 do
            s = s + a(j, i) * v[j]
        end
        atv[i] = s
    end
end

local function mul_atav(n, v, out, tmp)
    mul_av(n, v, tmp)
    mul_atv(n, tmp, out)
end

local t0 = os.clock()
local n = N
local u, v, tmp = {}, {}, {}
for i = 0, n - 1 do
    u[i] = 1.0
end
for _ = 1, 10 do
    mul_atav(n, u, v, tmp)
    mul_atav(n, v, u, tmp)
end
local vbv, vv = 0.0, 0.0
for i = 0, n - 1 do
    vbv = vbv + u[i] * v[i]
    vv = vv + v[i] * v[i]
end
local result = string.format("%.9f", math.sqrt(vbv / vv))
local dt = os.clock() - t0
print(result)
print(dt)
