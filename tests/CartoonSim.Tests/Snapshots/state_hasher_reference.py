# An independent transcription of the snapshot hash (docs/snapshot-format.md, "Checksum and state hash"), written
# from the description, not from StateHasher.cs: it prints the vectors StateHasherTests pins. Run: python3 THIS_FILE
M = (1 << 64) - 1
def splitmix(z):
    z &= M
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M
    return z ^ (z >> 31)
G = 0x9E3779B97F4A7C15
KEYS = [splitmix((i + 1) * G) for i in range(40)]
P1 = 11400714785074694791
def h(data, seed):
    acc = [splitmix(seed + (i + 1) * G) for i in range(8)]
    n = len(data)
    padded = data + bytes((-n) % 64)
    stripe = 0
    for at in range(0, len(padded), 64):
        s = padded[at:at + 64]
        for i in range(8):
            d = int.from_bytes(s[i * 8:i * 8 + 8], 'little')
            k = d ^ KEYS[stripe + i]
            acc[i ^ 1] = (acc[i ^ 1] + d) & M
            acc[i] = (acc[i] + (k & 0xFFFFFFFF) * (k >> 32)) & M
        stripe += 1
        if stripe == 16:
            stripe = 0
            for i in range(8):
                a = acc[i]
                a ^= a >> 47
                a ^= KEYS[24 + i]
                acc[i] = (a * 0x9E3779B1) & M
    x = (n * P1) & M
    for i in range(0, 8, 2):
        p = (acc[i] ^ KEYS[32 + i]) * (acc[i + 1] ^ KEYS[33 + i])
        x = (x + ((p >> 64) ^ (p & M))) & M
    x ^= x >> 37
    x = (x * 0x165667919E3779F9) & M
    x ^= x >> 32
    return x
data = bytes((i * 7 + 3) & 0xFF for i in range(1500))
for n in [0, 1, 63, 64, 100, 1024, 1500]:
    print(n, hex(h(data[:n], 0x43534E5000000002)))
