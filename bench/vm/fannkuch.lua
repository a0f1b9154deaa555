-- fannkuch: the Benchmarks Game's fannkuch-redux (same counting order as fannkuch.c), R runs.
local N = tonumber(arg and arg[1]) or 9
local R = 3

local function fannkuch(n)
    local perm, perm1, count = {}, {}, {}
    local r, checksum, max_flips, permutations = n, 0, 0, 0
    for i = 0, n - 1 do
        perm1[i] = i
    end
    while true do
        while r ~= 1 do
            count[r - 1] = r
            r = r - 1
        end
        for i = 0, n - 1 do
            perm[i] = perm1[i]
        end
        local flips = 0
        local k = perm[0]
        while k ~= 0 do
            local lo, hi = 0, k
            while lo < hi do
                perm[lo], perm[hi] = perm[hi], perm[lo]
                lo = lo + 1
                hi = hi - 1
            end
            flips = flips + 1
            k = perm[0]
        end
        if flips > max_flips then
            max_flips = flips
        end
        if permutations % 2 == 0 then
            checksum = checksum + flips
        else
            checksum = checksum - flips
        end
        while true do
            if r == n then
                return checksum, max_flips
            end
            local first = perm1[0]
            for i = 0, r - 1 do
                perm1[i] = perm1[i + 1]
            end
            perm1[r] = first
            count[r] = count[r] - 1
            if count[r] > 0 then
                break
            end
            r = r + 1
        end
        permutations = permutations + 1
    end
end

local t0 = os.clock()
local checksum, max_flips
for _ = 1, R do
    checksum, max_flips = fannkuch(N)
end
local dt = os.clock() - t0
print(checksum .. " " .. max_flips)
print(dt)
