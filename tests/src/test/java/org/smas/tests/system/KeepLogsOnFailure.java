package org.smas.tests.system;

import org.junit.jupiter.api.extension.ExtensionContext;
import org.junit.jupiter.api.extension.TestWatcher;

import java.io.IOException;

/** Deletes a system test's log directory when the test passed; a failed test keeps every log for CI. */
final class KeepLogsOnFailure implements TestWatcher {

    @Override
    public void testSuccessful(ExtensionContext context) {
        try {
            SystemLogs.delete(SystemLogs.dirFor(context));
        } catch (IOException e) {
            // leaving logs behind is harmless
        }
    }
}
