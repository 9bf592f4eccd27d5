kind: archetypes
style: /etc/passwd
