:digits 0
:mode
:nope
:format json
cos(1)
