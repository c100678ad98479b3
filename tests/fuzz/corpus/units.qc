1+2i+3j+4k
4k
