"""The web console: chat with the robot, watch its camera, read and undo its skills in a browser.

:mod:`.console` is the bus client (one more client of a running agent), :mod:`.server` the HTTP side
(aiohttp: the page, the JSON API, server-sent events); ``static/`` holds the page (plain HTML, CSS and
JavaScript, no build step).
"""
