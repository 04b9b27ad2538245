# One named slice of an observation vector: data[start : start + size].
string name
uint32 start
uint32 size
