# A sea state request (same fields and ranges as the scenario's `waves.*` keys; README).
string type              # calm | regular | irregular
int8 direction           # +1: waves travel towards +y (from starboard), -1: towards -y,
                         # 0: keep the current direction (so {type: calm} alone is valid)
float64 ramp_time        # [s] cross-fade time from the current sea, [0, 1e4]
# regular
float64 height           # [m] crest-to-trough height, (0, 30], H/lambda <= 1/7
float64 period           # [s] wave period, (0, 60]
float64 phase            # [rad] phase at t = 0, y = 0
# irregular
string spectrum          # jonswap | pierson_moskowitz | bretschneider
float64 hs               # [m] significant wave height Hm0, (0, 30]
float64 tp               # [s] peak period, (0, 30] (unused for pierson_moskowitz)
float64 gamma            # [-] JONSWAP peak enhancement, [1, 10]
uint32 components        # number of components, [20, 5000]
uint64 seed              # random-phase seed
