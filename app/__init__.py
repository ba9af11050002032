"""The assembly: the agent launcher, the command line, the REPL, transcripts and their player, dialogue.

Everything here may import anything; nothing in the kernel (``minidiarc.agent``) imports it.
"""
