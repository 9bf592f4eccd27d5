# expect: 4:1: expected spaces for indentation, got a tab
kind: validation
cases:
	- {sigma: 1, gamma: 1, epsilon: 0.5}
