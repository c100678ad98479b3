	π + foo
