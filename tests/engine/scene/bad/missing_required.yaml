# Neither duration nor a thread.
name: nothing
